// The samples a node refused, counted per topic: those whose callback threw (the guard of every
// subscription callback, in this layer) and those a service's own checks refused (a bad stamp, a
// field out of range). A sample from the wire must never take a service down: it is dropped,
// counted here (published as `rejected_samples` counters in the service's diagnostics) and logged
// once per topic and field.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace curvetrack::dds {

class SampleRejections {
 public:
  // Counts one refused sample of topic (a resolved ROS name, e.g. "/uav1/state"). The first time
  // a (topic, field) pair is seen, logs a warning naming both and why; later ones are counted only.
  // Thread-safe; never throws (it runs where an exception was just caught).
  void reject(const std::string& topic, const std::string& field, const std::string& why) noexcept;

  std::uint64_t total() const;
  std::uint64_t count(const std::string& topic) const;
  std::map<std::string, std::uint64_t> by_topic() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::uint64_t> by_topic_;
  std::uint64_t total_ = 0;
};

}  // namespace curvetrack::dds
