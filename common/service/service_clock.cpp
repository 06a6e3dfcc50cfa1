#include "service/service_clock.hpp"

#include "dds/sample_checks.hpp"
#include "dds/shutdown.hpp"

namespace curvetrack::service {

ServiceClock::ServiceClock(dds::Node& node, dds::topics::Service service, bool use_sim_time)
{
  clock_ = time::make_clock(use_sim_time ? time::ClockType::Sim : time::ClockType::Steady);
  // SIGINT/SIGTERM wake every sleeper on every clock of the process.
  dds::Shutdown::on_shutdown([] { time::request_shutdown(); });
  if (use_sim_time) {
    sim_ = static_cast<time::SimClock*>(clock_.get());
    time::SimClock* sim = sim_;
    clock_sub_ =
        node.create_subscription(dds::topics::kClock, service,  // latched: the current time at once on joining
                                 [sim, &node](const curvetrack_msgs::msg::Clock& msg, const dds::MessageInfo&) {
                                   if (dds::accept_stamp(node, "/clock", "clock", msg.clock()))
                                     sim->set_time(time::from_idl(msg.clock()));
                                 });
  }
}

ServiceClock::~ServiceClock()
{
  clock_sub_.reset();  // no /clock callback may run into a destroyed clock
}

}  // namespace curvetrack::service
