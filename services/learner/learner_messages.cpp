#include "learner/learner_messages.hpp"

#include "time/time_point.hpp"

namespace curvetrack::learner {

FlightSample from_msg(const curvetrack_msgs::msg::IrlSample& m)
{
  FlightSample s;
  s.irl.policy_version = m.policy_version();
  for (int i = 0; i < 3; ++i) {
    s.irl.e_start[i] = m.e_start()[i];
    s.irl.e_end[i] = m.e_end()[i];
  }
  s.irl.rho = m.rho();
  s.irl.interval = m.interval();
  s.episode = m.episode();
  s.end_ns = time::from_idl(m.header().stamp());
  return s;
}

curvetrack_msgs::msg::IrlSample to_msg(const FlightSample& s)
{
  curvetrack_msgs::msg::IrlSample m;
  time::to_idl(s.end_ns, m.header().stamp());
  m.policy_version(s.irl.policy_version);
  m.episode(s.episode);
  for (int i = 0; i < 3; ++i) {
    m.e_start()[i] = s.irl.e_start[i];
    m.e_end()[i] = s.irl.e_end[i];
  }
  m.rho(s.irl.rho);
  m.interval(s.irl.interval);
  return m;
}

}  // namespace curvetrack::learner
