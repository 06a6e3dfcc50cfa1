// The IDL-driven CDR decoder against Fast DDS' generated serialisation: every contract type's
// sample decodes with every field where the generated code put it; damaged payloads and
// unsupported IDL are refused with the offset or line; YAML and CSV print fields by name.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "cdr/cdr_decoder.hpp"
#include "cdr/idl_schema.hpp"
#include "cdr/value_format.hpp"
#include "curvetrack_msgs/idl_text.hpp"
#include "dds/message_pubsub_types.hpp"
#include "dds/message_types.hpp"
#include "support/sample_messages.hpp"

namespace curvetrack::cdr {
namespace {

template <class Msg>
std::vector<std::uint8_t> serialize(const Msg& msg)
{
  typename dds::MessageTraits<Msg>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<Msg*>(&msg))());
  EXPECT_TRUE(type.serialize(const_cast<Msg*>(&msg), &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

template <class Msg>
Value decode_sample(const Msg& msg)
{
  // The IDL is found from the DDS name (as a recorder or curvetrack-topic has it); the decoder
  // works with the IDL struct's name.
  const std::string type = dds::MessageTraits<Msg>::kIdlName;
  const IdlSchema schema =
      IdlSchema::parse(curvetrack_msgs::self_contained_idl(dds::MessageTraits<Msg>::kTypeName), type);
  const auto bytes = serialize(msg);
  return decode(schema, type, bytes.data(), bytes.size());
}

TEST(Cdr, EveryContractTypeDecodesExactlyAndSeedsDiffer)
{
  int types = 0;
  dds::for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    const Value a = decode_sample(test::make_sample<Msg>(3));
    const Value b = decode_sample(test::make_sample<Msg>(4));
    EXPECT_FALSE(a.fields.empty()) << dds::MessageTraits<Msg>::kTypeName;
    EXPECT_NE(csv_row(a), csv_row(b)) << dds::MessageTraits<Msg>::kTypeName;
    EXPECT_FALSE(flatten(a).empty());
    ++types;
  });
  EXPECT_EQ(types, 16);
}

TEST(Cdr, PathFieldsLandWhereTheGeneratedCodePutThem)
{
  const auto p = test::make_sample<curvetrack_msgs::msg::Path>(9);
  const Value v = decode_sample(p);
  EXPECT_EQ(v["header"]["stamp"]["sec"].integer, p.header().stamp().sec());
  EXPECT_EQ(v["header"]["stamp"]["nanosec"].unsigned_integer, p.header().stamp().nanosec());
  EXPECT_EQ(v["header"]["frame_id"].text, p.header().frame_id());
  EXPECT_EQ(v["path_id"].unsigned_integer, p.path_id());
  EXPECT_EQ(v["closed"].boolean, p.closed());
  EXPECT_EQ(v["v_d"].real, p.v_d());
  EXPECT_EQ(v["box"]["w_max"].real, p.box().w_max());
  ASSERT_EQ(v["control_points"].items.size(), p.control_points().size());
  for (size_t i = 0; i < p.control_points().size(); ++i) {
    EXPECT_EQ(v["control_points"].items[i]["x"].real, p.control_points()[i].x());
    EXPECT_EQ(v["control_points"].items[i]["y"].real, p.control_points()[i].y());
  }
  ASSERT_EQ(v["samples"].items.size(), p.samples().size());
  EXPECT_EQ(v["samples"].items.back()["kappa"].real, p.samples().back().kappa());
}

TEST(Cdr, DiagnosticsAndPolicyStringsSequencesArrays)
{
  const auto d = test::make_sample<curvetrack_msgs::msg::Diagnostics>(5);
  const Value dv = decode_sample(d);
  EXPECT_EQ(dv["node"].text, d.node());
  EXPECT_EQ(dv["level"].unsigned_integer, d.level());
  EXPECT_EQ(dv["heartbeat"].unsigned_integer, d.heartbeat());
  ASSERT_EQ(dv["counters"].items.size(), d.counters().size());
  EXPECT_EQ(dv["counters"].items[0]["name"].text, d.counters()[0].name());
  EXPECT_EQ(dv["counters"].items[0]["value"].integer, d.counters()[0].value());

  const auto p = test::make_sample<curvetrack_msgs::msg::Policy>(6);
  const Value pv = decode_sample(p);
  ASSERT_EQ(pv["q"].items.size(), 9u);
  EXPECT_EQ(pv["q"].items[8].real, p.q()[8]);
  EXPECT_EQ(pv["r"].items[3].real, p.r()[3]);
  ASSERT_EQ(pv["weights"].items.size(), p.weights().size());
  EXPECT_EQ(pv["weights"].items.back().real, p.weights().back());
}

TEST(Cdr, DamagedPayloadsAreRefusedWithTheOffset)
{
  const std::string type = "curvetrack_msgs::msg::Path";
  const IdlSchema schema = IdlSchema::parse(curvetrack_msgs::self_contained_idl(type));
  auto bytes = serialize(test::make_sample<curvetrack_msgs::msg::Path>(2));
  EXPECT_THROW(decode(schema, type, bytes.data(), bytes.size() - 8), DecodeError);
  EXPECT_THROW(decode(schema, type, bytes.data(), 3), DecodeError);
  auto bad_header = bytes;
  bad_header[1] = 0x07;  // XCDR2
  EXPECT_THROW(decode(schema, type, bad_header.data(), bad_header.size()), DecodeError);
  auto longer = bytes;
  longer.resize(longer.size() + 8, 0);
  try {
    decode(schema, type, longer.data(), longer.size());
    ADD_FAILURE() << "bytes left over must be refused";
  } catch (const DecodeError& e) {
    EXPECT_EQ(e.offset(), bytes.size());
  }
  // frame_id's length field (after 4 + 8 bytes of stamp) claims more than the payload holds.
  auto huge = bytes;
  huge[12] = 0xff;
  huge[13] = 0xff;
  huge[14] = 0xff;
  try {
    decode(schema, type, huge.data(), huge.size());
    ADD_FAILURE();
  } catch (const DecodeError& e) {
    EXPECT_EQ(e.offset(), 12u);
    EXPECT_NE(std::string(e.what()).find("header.frame_id"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decode(schema, "curvetrack_msgs::msg::Nope", bytes.data(), bytes.size()), std::invalid_argument);
}

TEST(Cdr, IdlErrorsNameTheLine)
{
  EXPECT_NO_THROW(IdlSchema::parse("module a { @final struct B { long x, y[2][3]; sequence<string, 4> s; }; };"));
  const IdlSchema s = IdlSchema::parse("module a { struct B { unsigned long long u; }; struct C { B b; ::a::B c; }; };");
  ASSERT_NE(s.find("::a::C"), nullptr);
  EXPECT_EQ(s.find("a::C")->fields[1].type.struct_name, "a::B");
  const auto line_of = [](const std::string& text) {
    try {
      IdlSchema::parse(text, "t.idl");
    } catch (const IdlError& e) {
      return e.line();
    }
    return -1;
  };
  EXPECT_EQ(line_of("module a {\nstruct B {\n  Unknown u;\n};\n};"), 3);
  EXPECT_EQ(line_of("module a {\n enum E { X };\n};"), 2);
  EXPECT_EQ(line_of("module a {\nstruct B {\n  long x;\n  long x;\n};\n};"), 4);
  EXPECT_EQ(line_of("module a {\nstruct B {\n  long x\n};\n};"), 4);
  EXPECT_EQ(line_of("struct B { double d[0]; };"), 1);
  EXPECT_EQ(line_of("module a { struct B { long x; };"), 1);
  EXPECT_EQ(line_of("module a {\nconst uint8 K = ;\n};"), 2);
  EXPECT_EQ(line_of("module a {\nstruct B { long x; };\nconst B K = 1;\n};"), 3);
  EXPECT_EQ(line_of("module a {\nconst uint8 K = 1;\nconst uint8 K = 2;\n};"), 3);
}

TEST(Cdr, ConstantsAreKeptAndDoNotChangeTheLayout)
{
  // rosidl's convention: a message's constants in module <Message>_Constants.
  const IdlSchema s = IdlSchema::parse(
      "module m { module T_Constants { const uint8 A = 3; const int32 B = -7; const double C = 1.5;\n"
      "const string D = \"x\"; const boolean E = TRUE; }; @final struct T { uint8 code; }; };");
  EXPECT_EQ(s.constants().at("m::T_Constants::A"), "3");
  EXPECT_EQ(s.constants().at("m::T_Constants::B"), "-7");
  EXPECT_EQ(s.constants().at("m::T_Constants::C"), "1.5");
  EXPECT_EQ(s.constants().at("m::T_Constants::D"), "\"x\"");
  EXPECT_EQ(s.constants().at("m::T_Constants::E"), "TRUE");
  const std::vector<std::uint8_t> bytes = {0, 1, 0, 0, 2};
  EXPECT_EQ(to_yaml(decode(s, "m::T", bytes.data(), bytes.size())), "code: 2\n");
  // The contract's own constants, as embedded for recordings.
  const IdlSchema state = IdlSchema::parse(curvetrack_msgs::self_contained_idl("curvetrack_msgs::msg::VehicleState"));
  EXPECT_EQ(state.constants().at("curvetrack_msgs::msg::VehicleState_Constants::STATUS_FAILED"), "3");
  EXPECT_EQ(std::to_string(curvetrack_msgs::msg::VehicleState_Constants::STATUS_FAILED), "3")
      << "fastddsgen generated the same constant";
}

TEST(Cdr, YamlAndCsvPrintFieldsByName)
{
  const IdlSchema s = IdlSchema::parse(
      "module m { struct P { double x; }; struct T { string name; boolean on; sequence<P> ps; double a[2]; "
      "sequence<double> empty; }; };");
  // name 'it''s', on true, ps [{1.5}, {-2}], a [0.1, 3], empty [].
  const std::vector<std::uint8_t> bytes = {
      0, 1, 0, 0,                                      // CDR_LE
      5, 0, 0, 0, 'i', 't', '\'', 's', 0,              // name (at 0: length 5)
      1,                                               // on
      0, 0,                                            // pad to 4
      2, 0, 0, 0,                                      // ps: 2 items (at 12)
      0, 0, 0, 0, 0, 0, 0xf8, 0x3f,                    // 1.5 (at 16: aligned to 8)
      0, 0, 0, 0, 0, 0, 0, 0xc0,                       // -2
      0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0x3f,  // 0.1
      0, 0, 0, 0, 0, 0, 8, 0x40,                       // 3
      0, 0, 0, 0,                                      // empty
  };
  const Value v = decode(s, "m::T", bytes.data(), bytes.size());
  EXPECT_EQ(to_yaml(v), "name: 'it''s'\non: true\nps:\n- x: 1.5\n- x: -2.0\na:\n- 0.1\n- 3.0\nempty: []\n");
  EXPECT_EQ(csv_header(v), "name,on,ps[0].x,ps[1].x,a[0],a[1]");
  EXPECT_EQ(csv_row(v), "it's,true,1.5,-2.0,0.1,3.0");
  EXPECT_EQ(format_real(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_real(1e20), "1e+20");
  // Everyday values positionally: %g's shortest form of 10 is "1e+01" (what `topic echo` printed
  // for a box's v_min), of 20 "2e+01".
  EXPECT_EQ(format_real(10.0), "10.0");
  EXPECT_EQ(format_real(20.0), "20.0");
  EXPECT_EQ(format_real(-300.0), "-300.0");
  EXPECT_EQ(format_real(1500.0), "1500.0");
  EXPECT_EQ(format_real(0.6), "0.6");
  EXPECT_EQ(format_real(2.5e-5), "2.5e-05");
}

}  // namespace
}  // namespace curvetrack::cdr
