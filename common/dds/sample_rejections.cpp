#include "dds/sample_rejections.hpp"

#include "service/log.hpp"

namespace curvetrack::dds {

void SampleRejections::reject(const std::string& topic, const std::string& field, const std::string& why) noexcept
{
  try {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++by_topic_[topic];
      ++total_;
    }
    service::log::warn_once("rejected:" + topic + ":" + field,
                            topic + " sample rejected: " + field + ": " + why + " (counted in rejected_samples)");
  } catch (...) {
    // Out of memory while counting: the sample is dropped all the same.
  }
}

std::uint64_t SampleRejections::total() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return total_;
}

std::uint64_t SampleRejections::count(const std::string& topic) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = by_topic_.find(topic);
  return it == by_topic_.end() ? 0 : it->second;
}

std::map<std::string, std::uint64_t> SampleRejections::by_topic() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return by_topic_;
}

}  // namespace curvetrack::dds
