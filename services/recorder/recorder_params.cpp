#include "recorder/recorder_params.hpp"

#include "core/input_error.hpp"
#include "recorder/recording_writer.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::recorder {

config::Schema RecorderParams::schema()
{
  config::Schema s("recorder",
                   "Records every topic of the contract (all namespaces, or the chosen ones, as vehicles appear) into an "
                   "MCAP file; SIGINT/SIGTERM closes it indexed. --recover FILE repairs a file cut by SIGKILL.");
  s.add_string("output", "", "output MCAP file (default: recording-YYYYmmdd-HHMMSS.mcap)");
  s.add_string_list("namespaces", {}, "record only topics under these namespaces ('/' = root-level topics); [] = all");
  s.add_string_list("allow", {}, "record only topics matching one of these patterns (* and ?); [] = all");
  s.add_string_list("deny", {}, "never record topics matching these patterns");
  s.add_int("chunk_size", 1 << 20, "B", "MCAP chunk size").range(4096, 1 << 30);
  s.add_double("max_chunk_duration", 1.0, "s", "an open chunk is written out after this long (bounds a SIGKILL's loss)")
      .range(0.01, 3600.0);
  s.add_int("reader_depth", 1000, "1", "history depth of the recorder's readers").range(1, 100000);
  s.add_string("schema_encoding", "omgidl",
               "how the file describes its types: omgidl (the IDL of idl/) or ros2msg (the .msg files of idl/ros2, "
               "with rosbag2's offered_qos_profiles: ROS 2 tooling opens the file natively)")
      .one_of({"omgidl", "ros2msg"});
  return s;
}

RecorderParams RecorderParams::from(const config::ParameterSet& p)
{
  RecorderParams r;
  r.output = p.get_string("output");
  r.namespaces = p.get_string_list("namespaces");
  r.allow = p.get_string_list("allow");
  r.deny = p.get_string_list("deny");
  r.chunk_size = p.get_int("chunk_size");
  r.max_chunk_duration = p.get_double("max_chunk_duration");
  r.reader_depth = p.get_int("reader_depth");
  r.schema_encoding = p.get_string("schema_encoding");
  try {
    TopicFilter(r.namespaces, r.allow, r.deny);
  } catch (const TopicFilterError& e) {
    throw p.error(e.list(), e.what());
  }
  return r;
}

config::CommandLine RecorderFlags::command_line()
{
  config::CommandLine cl;
  cl.add_option("--output", "FILE", "output MCAP file (same as -p output:=FILE)", &output);
  cl.add_option("-o", "FILE", "same as --output", &output);
  cl.add_option("--recover", "FILE", "rewrite FILE (cut by a SIGKILL) as a complete indexed file, then exit; "
                                     "with --output, write the result there instead of in place", &recover);
  cl.add_option("--namespaces", "NS,NS", "record only these namespaces ('/' = root-level topics)", &namespaces);
  cl.add_option("--allow", "PATTERN,PATTERN", "record only matching topics, e.g. '/uav*/sensors/*'", &allow);
  cl.add_option("--deny", "PATTERN,PATTERN", "never record matching topics, e.g. '*/diagnostics'", &deny);
  cl.add_option("--schema-encoding", "omgidl|ros2msg",
                "schemas as OMG IDL (default) or as ROS 2 .msg with rosbag2's QoS metadata "
                "(same as -p schema_encoding:=...)",
                &schema_encoding);
  return cl;
}

void RecorderFlags::apply(RecorderParams& params) const
{
  if (!output.empty()) params.output = output;
  if (!namespaces.empty()) params.namespaces = split_list(namespaces);
  if (!allow.empty()) params.allow = split_list(allow);
  if (!deny.empty()) params.deny = split_list(deny);
  if (!schema_encoding.empty()) {
    try {
      parse_schema_encoding(schema_encoding);
    } catch (const std::invalid_argument& e) {
      throw InputError("<command line>", "--schema-encoding", 0, e.what());
    }
    params.schema_encoding = schema_encoding;
  }
  try {
    TopicFilter(params.namespaces, params.allow, params.deny);
  } catch (const TopicFilterError& e) {
    throw InputError("<command line>", "--" + e.list(), 0, e.what());
  }
}

}  // namespace curvetrack::recorder
