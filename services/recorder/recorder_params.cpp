#include "recorder/recorder_params.hpp"

#include "core/input_error.hpp"
#include "recorder/recording_writer.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::recorder {

config::Schema RecorderParams::schema()
{
  // Every default is the struct's (recorder_params.hpp), so the two cannot drift apart.
  const RecorderParams d;
  config::Schema s("recorder",
                   "Records every topic of the contract (all namespaces, or the chosen ones, as vehicles appear) into an "
                   "MCAP file; SIGINT/SIGTERM closes it indexed. --recover FILE repairs a file cut by SIGKILL.");
  s.add_string("output", d.output, "output MCAP file (default: recording-YYYYmmdd-HHMMSS.mcap)");
  TopicSelection::add_keys(s, "record");
  s.add_int("chunk_size", d.chunk_size, "B", "MCAP chunk size").range(4096, 1 << 30);
  s.add_double("max_chunk_duration", d.max_chunk_duration, "s",
               "an open chunk is written out after this long (bounds a SIGKILL's loss)")
      .range(0.01, 3600.0);
  s.add_int("reader_depth", d.reader_depth, "1", "history depth of the recorder's readers").range(1, 100000);
  s.add_string("schema_encoding", d.schema_encoding,
               "how the file describes its types: omgidl (the IDL of idl/) or ros2msg (the .msg files of idl/ros2, "
               "with rosbag2's offered_qos_profiles: ROS 2 tooling opens the file natively)")
      .one_of({"omgidl", "ros2msg"});
  return s;
}

RecorderParams RecorderParams::from(const config::ParameterSet& p)
{
  RecorderParams r;
  r.output = p.get_string("output");
  r.topics = TopicSelection::from(p);
  r.chunk_size = p.get_int("chunk_size");
  r.max_chunk_duration = p.get_double("max_chunk_duration");
  r.reader_depth = p.get_int("reader_depth");
  r.schema_encoding = p.get_string("schema_encoding");
  return r;
}

config::CommandLine RecorderFlags::command_line()
{
  config::CommandLine cl;
  cl.add_option("--output", "FILE", "output MCAP file (same as -p output:=FILE)", &output);
  cl.add_option("-o", "FILE", "same as --output", &output);
  cl.add_option("--recover", "FILE", "rewrite FILE (cut by a SIGKILL) as a complete indexed file, then exit; "
                                     "with --output, write the result there instead of in place", &recover);
  topics.add_to(cl, "record", ", e.g. '/uav*/sensors/*'", ", e.g. '*/diagnostics'");
  cl.add_option("--schema-encoding", "omgidl|ros2msg",
                "schemas as OMG IDL (default) or as ROS 2 .msg with rosbag2's QoS metadata "
                "(same as -p schema_encoding:=...)",
                &schema_encoding);
  return cl;
}

void RecorderFlags::apply(RecorderParams& params) const
{
  if (!output.empty()) params.output = output;
  if (!schema_encoding.empty()) {
    try {
      parse_schema_encoding(schema_encoding);
    } catch (const std::invalid_argument& e) {
      throw InputError("<command line>", "--schema-encoding", 0, e.what());
    }
    params.schema_encoding = schema_encoding;
  }
  topics.apply(params.topics);
}

}  // namespace curvetrack::recorder
