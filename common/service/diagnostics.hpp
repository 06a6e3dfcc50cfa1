// A service's health on `diagnostics`: level, message, heartbeat and named counters, published
// at a fixed wall-clock rate from its own thread. Counters are cheap to bump from any thread
// (control loop, DDS callbacks). The node's refused samples (dds::SampleRejections) are always
// among them: `rejected_samples` (all topics) and `rejected_samples:<topic>` per topic.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "curvetrack_msgs/Diagnostics.h"
#include "dds/node.hpp"

namespace curvetrack::service {

enum class Level : uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

class Diagnostics {
 public:
  // Publishes on "diagnostics" (relative to the node namespace) every period; period 0: never
  // on its own (publish_now() only, e.g. for tests).
  // ns: publish on ns/diagnostics as node ns/<node name> instead (a process that serves several
  // vehicles, one Diagnostics each); the node's refused samples of every topic are in each.
  Diagnostics(dds::Node& node, std::string service, std::chrono::milliseconds period = std::chrono::milliseconds(1000),
              const std::string& ns = "");
  ~Diagnostics();

  // A counter by name, created at zero on first use; the reference stays valid.
  std::atomic<int64_t>& counter(const std::string& name);
  void increment(const std::string& name, int64_t by = 1) { counter(name).fetch_add(by); }
  int64_t value(const std::string& name);

  void set_status(Level level, const std::string& message);
  void publish_now();
  curvetrack_msgs::msg::Diagnostics snapshot();

 private:
  void run();

  std::string service_;
  std::string node_name_;
  std::shared_ptr<dds::SampleRejections> rejections_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::Diagnostics>> pub_;
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<std::atomic<int64_t>>> counters_;
  Level level_ = Level::kOk;
  std::string message_ = "ok";
  uint64_t heartbeat_ = 0;
  std::chrono::milliseconds period_;
  std::condition_variable stop_cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace curvetrack::service
