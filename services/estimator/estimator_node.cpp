#include "estimator/estimator_node.hpp"

#include "dds/sample_checks.hpp"
#include "dds/shutdown.hpp"
#include "estimation/vehicle_state_message.hpp"
#include "service/log.hpp"
#include "time/rate.hpp"

namespace curvetrack::estimator {

namespace msg = curvetrack_msgs::msg;
constexpr dds::topics::Service kSelf = dds::topics::Service::kEstimator;

EstimatorNode::EstimatorNode(dds::Node& node, EstimatorParams params)
    : node_(node), params_(params), estimator_(params_.ekf), clock_(node, kSelf, params_.use_sim_time)
{
  diagnostics_ = std::make_unique<service::Diagnostics>(node_, "estimator");
  // Durable: a controller whose reader matches after a state was published (start-up) still gets
  // it: in lockstep the sim waits for the answer to exactly that state.
  // keep_all: a lagging recorder is repaired from the history (a loop stream of dds/topics.hpp).
  state_pub_ = node_.create_publisher(dds::topics::kState, kSelf);
  gnss_sub_ = node_.create_subscription(dds::topics::kGnss, kSelf, [this](const msg::Gnss& m, const dds::MessageInfo&) {
    if (!dds::accept_stamp(node_, "sensors/gnss", "header.stamp", m.header().stamp())) return;
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_.on_gnss(from_msg(m));
  });
  imu_sub_ = node_.create_subscription(dds::topics::kImu, kSelf, [this](const msg::Imu& m, const dds::MessageInfo&) {
    if (!dds::accept_stamp(node_, "sensors/imu", "header.stamp", m.header().stamp())) return;
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_.on_imu(from_msg(m));
  });
  airspeed_sub_ =
      node_.create_subscription(dds::topics::kAirspeed, kSelf, [this](const msg::Airspeed& m, const dds::MessageInfo&) {
        if (!dds::accept_stamp(node_, "sensors/airspeed", "header.stamp", m.header().stamp())) return;
        std::lock_guard<std::mutex> lock(mutex_);
        estimator_.on_airspeed(from_msg(m));
      });
  if (params_.reset_on_episode) {
    episode_sub_ = node_.create_subscription(
        dds::topics::kEpisode, kSelf, [this](const msg::EpisodeStart& m, const dds::MessageInfo&) {
          if (!dds::accept_stamp(node_, "sim/episode", "header.stamp", m.header().stamp())) return;
          std::lock_guard<std::mutex> lock(mutex_);
          estimator_.on_episode_start(stamp_seconds(m.header().stamp()));
        });
  }
  if (params_.publish_mode == PublishMode::kClock) {
    // Runs in the /clock callback: the sim published this step's sensors before /clock.
    on_clock_ = clock_.sim_clock()->on_advance(
        [this](const time::TimePoint& now, const time::TimePoint&) { publish_at(now.nanoseconds()); });
  }
}

EstimatorNode::~EstimatorNode()
{
  on_clock_.reset();
  gnss_sub_.reset();
  imu_sub_.reset();
  airspeed_sub_.reset();
  episode_sub_.reset();
}

void EstimatorNode::publish_at(std::int64_t t_ns)
{
  estimation::VehicleEstimate s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = estimator_.state_at(t_ns);
  }
  state_pub_->publish(estimation::to_msg(s));
}

void EstimatorNode::update_diagnostics()
{
  EstimatorCounters c;
  estimation::EstimateStatus status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = estimator_.counters();
    status = estimator_.ekf().initialized() ? estimator_.ekf().status_at(estimator_.ekf().time())
                                            : estimation::EstimateStatus::kInitializing;
  }
  auto set = [&](const char* name, std::uint64_t v) { diagnostics_->counter(name).store(static_cast<std::int64_t>(v)); };
  set("gnss_accepted", c.gnss_accepted);
  set("imu_accepted", c.imu_accepted);
  set("airspeed_accepted", c.airspeed_accepted);
  set("late_fused", c.late_fused);
  set("too_old_rejected", c.too_old_rejected);
  set("outliers_rejected", c.outliers_rejected);
  set("gnss_reinitialisations", c.gnss_reinitialisations);
  set("imu_reinitialisations", c.imu_reinitialisations);
  set("invalid_rejected", c.invalid_rejected);
  set("gnss_no_fix", c.gnss_no_fix);
  set("before_episode", c.before_episode);
  set("states", c.states);
  set("degraded_states", c.degraded_states);
  switch (status) {
    case estimation::EstimateStatus::kOk: diagnostics_->set_status(service::Level::kOk, "ok"); break;
    case estimation::EstimateStatus::kDegraded: diagnostics_->set_status(service::Level::kWarn, "degraded: no GNSS"); break;
    case estimation::EstimateStatus::kInitializing: diagnostics_->set_status(service::Level::kWarn, "initializing"); break;
    case estimation::EstimateStatus::kFailed: diagnostics_->set_status(service::Level::kError, "failed"); break;
  }
}

int EstimatorNode::run()
{
  service::log::info() << "running, state "
                       << (params_.publish_mode == PublishMode::kClock
                               ? "once per /clock step"
                               : "at " + std::to_string(params_.publish_rate) + " Hz");
  if (params_.publish_mode == PublishMode::kClock) {
    while (!dds::Shutdown::wait_for(std::chrono::milliseconds(250))) update_diagnostics();
  } else {
    time::Rate rate(clock_.clock(), params_.publish_rate);
    auto last = std::chrono::steady_clock::now();
    while (!dds::Shutdown::requested() && rate.sleep()) {
      publish_at(clock_.now().nanoseconds());
      if (std::chrono::steady_clock::now() - last > std::chrono::milliseconds(250)) {
        update_diagnostics();
        last = std::chrono::steady_clock::now();
      }
    }
  }
  update_diagnostics();
  const EstimatorCounters c = estimator_.counters();
  service::log::info() << "states " << c.states << ", gnss " << c.gnss_accepted << ", imu " << c.imu_accepted
                       << ", airspeed " << c.airspeed_accepted << ", late " << c.late_fused << ", outliers "
                       << c.outliers_rejected << ", too old " << c.too_old_rejected << ", reinit gnss "
                       << c.gnss_reinitialisations << ", reinit imu " << c.imu_reinitialisations;
  return 0;
}

}  // namespace curvetrack::estimator
