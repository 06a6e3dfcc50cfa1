// curvetrack-recorder's parameters (ROS 2 params file / -p) and its own flags.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/command_line.hpp"
#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "recorder/topic_selection.hpp"

namespace curvetrack::recorder {

struct RecorderParams {
  std::string output;                   // "" -> recording-YYYYmmdd-HHMMSS.mcap
  TopicSelection topics;                // which topics ({} lists: all)
  std::int64_t chunk_size = 1 << 20;    // [B]
  double max_chunk_duration = 1.0;      // [s] an open chunk is written out at least this often
  std::int64_t reader_depth = 1000;     // keep_last depth of the recorder's readers
  std::string schema_encoding = "omgidl";  // "omgidl" | "ros2msg" (recording_writer.hpp, SchemaEncoding)

  static config::Schema schema();
  static RecorderParams from(const config::ParameterSet& p);
};

// The flags (they override the parameters of the same name); lists are comma-separated.
struct RecorderFlags {
  std::string output;
  std::string recover;  // --recover FILE: rewrite FILE as an indexed file and exit
  TopicSelectionFlags topics;
  std::string schema_encoding;
  config::CommandLine command_line();
  // Applies the given flags to params; throws InputError for a bad list entry or encoding.
  void apply(RecorderParams& params) const;
};

}  // namespace curvetrack::recorder
