// The replay over DDS: one raw publisher per replayed channel (the recorded DDS type and QoS),
// messages in log-time order on the ReplaySchedule.
#pragma once

#include <iosfwd>

#include "dds/node.hpp"
#include "replay/replay_params.hpp"

namespace curvetrack::replay {

// Checks the whole file first (every CRC, to the closing magic) so that a truncated or corrupt
// recording is refused before anything is published: throws mcap::FormatError naming the byte
// offset. Then publishes until the end or dds::Shutdown. Returns the exit code: 0 done, 1 if the
// subscribers did not come within wait_timeout or a sample was refused. Throws
// std::invalid_argument for a channel it cannot replay.
int run_replay(dds::Node& node, const ReplayParams& params, std::ostream& log);

}  // namespace curvetrack::replay
