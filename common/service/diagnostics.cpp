#include "service/diagnostics.hpp"

#include "time/time_point.hpp"

namespace curvetrack::service {

// Level is published as Diagnostics.level: the codes of idl/Diagnostics.idl.
namespace LevelCode = curvetrack_msgs::msg::Diagnostics_Constants;
static_assert(static_cast<std::uint8_t>(Level::kOk) == LevelCode::LEVEL_OK &&
              static_cast<std::uint8_t>(Level::kWarn) == LevelCode::LEVEL_WARN &&
              static_cast<std::uint8_t>(Level::kError) == LevelCode::LEVEL_ERROR &&
              static_cast<std::uint8_t>(Level::kStale) == LevelCode::LEVEL_STALE);

Diagnostics::Diagnostics(dds::Node& node, std::string service, std::chrono::milliseconds period, const std::string& ns)
    : service_(std::move(service)),
      node_name_(ns.empty() ? node.fully_qualified_name() : ns + "/" + node.name()),
      rejections_(node.rejections()),
      period_(period)
{
  // A flight service by its name; anything else (a test, a tool) as a tool.
  const dds::topics::Service writer = dds::topics::service_named(service_).value_or(dds::topics::Service::kTools);
  pub_ = node.create_publisher(dds::topics::kDiagnostics, writer, ns);
  if (period_.count() > 0) thread_ = std::thread([this] { run(); });
}

Diagnostics::~Diagnostics()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::atomic<int64_t>& Diagnostics::counter(const std::string& name)
{
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = counters_[name];
  if (!slot) slot = std::make_unique<std::atomic<int64_t>>(0);
  return *slot;
}

int64_t Diagnostics::value(const std::string& name) { return counter(name).load(); }

void Diagnostics::set_status(Level level, const std::string& message)
{
  std::lock_guard<std::mutex> lock(mutex_);
  level_ = level;
  message_ = message;
}

curvetrack_msgs::msg::Diagnostics Diagnostics::snapshot()
{
  std::lock_guard<std::mutex> lock(mutex_);
  curvetrack_msgs::msg::Diagnostics msg;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  time::to_idl(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count(), msg.header().stamp());
  msg.service(service_);
  msg.node(node_name_);
  msg.level(static_cast<uint8_t>(level_));
  msg.message(message_);
  msg.heartbeat(++heartbeat_);
  auto add = [&msg](const std::string& name, int64_t value) {
    curvetrack_msgs::msg::Counter c;
    c.name(name);
    c.value(value);
    msg.counters().push_back(c);
  };
  for (auto& [name, value] : counters_) add(name, value->load());
  add("rejected_samples", static_cast<int64_t>(rejections_->total()));
  for (const auto& [topic, n] : rejections_->by_topic()) add("rejected_samples:" + topic, static_cast<int64_t>(n));
  return msg;
}

void Diagnostics::publish_now() { pub_->publish(snapshot()); }

void Diagnostics::run()
{
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (stop_cv_.wait_for(lock, period_, [this] { return stop_; })) break;
    lock.unlock();
    publish_now();
    lock.lock();
  }
}

}  // namespace curvetrack::service
