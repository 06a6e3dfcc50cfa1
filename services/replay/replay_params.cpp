#include "replay/replay_params.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::replay {

config::Schema ReplayParams::schema()
{
  const ReplayParams d;
  config::Schema s("replay",
                   "Republishes an MCAP recording over DDS with its original timing (scaled by rate), or as fast as "
                   "possible; payloads go out byte for byte with the recorded type and QoS.");
  s.add_double("rate", d.rate, "1", "speed factor: 1 = original timing, 2 = twice as fast, 0 = as fast as possible")
      .min(0.0);
  recorder::TopicSelection::add_keys(s, "replay");
  s.add_int("wait_subscribers", d.wait_subscribers, "1",
            "before starting, wait until every replayed topic has this many subscribers")
      .range(0, 1000);
  s.add_double("wait_timeout", d.wait_timeout, "s", "how long to wait for the subscribers").greater_than(0.0);
  s.add_bool("stay", d.stay, "after the last message, keep publishing latched topics until SIGINT");
  return s;
}

ReplayParams ReplayParams::from(const config::ParameterSet& p)
{
  ReplayParams r;
  r.rate = p.get_double("rate");
  r.topics = recorder::TopicSelection::from(p);
  r.wait_subscribers = p.get_int("wait_subscribers");
  r.wait_timeout = p.get_double("wait_timeout");
  r.stay = p.get_bool("stay");
  return r;
}

config::CommandLine ReplayFlags::command_line()
{
  config::CommandLine cl;
  cl.allow_positional("FILE", "the MCAP recording to replay", &positional, 1, 1);
  cl.add_option("--rate", "X", "speed factor (1: original timing; 0: as fast as possible)", &rate);
  cl.add_switch("--fast", "as fast as possible (same as --rate 0)", &fast);
  topics.add_to(cl, "replay", "", "");
  cl.add_option("--wait-subscribers", "N", "start once every topic has N subscribers", &wait_subscribers);
  cl.add_switch("--stay", "keep the publishers alive after the last message, until SIGINT", &stay);
  return cl;
}

void ReplayFlags::apply(ReplayParams& params) const
{
  const std::string where = "<command line>";
  if (!positional.empty()) params.file = positional.front();
  if (!rate.empty()) {
    try {
      std::size_t used = 0;
      const double r = std::stod(rate, &used);
      if (used != rate.size() || !std::isfinite(r) || r < 0.0) throw std::invalid_argument(rate);
      params.rate = r;
    } catch (const std::exception&) {
      throw InputError(where, "--rate", 0, "needs a number >= 0 (0: as fast as possible), got '" + rate + "'");
    }
  }
  if (fast) {
    if (!rate.empty() && params.rate != 0.0) throw InputError(where, "--fast", 0, "conflicts with --rate " + rate);
    params.rate = 0.0;
  }
  if (!wait_subscribers.empty()) {
    try {
      std::size_t used = 0;
      const long n = std::stol(wait_subscribers, &used);
      if (used != wait_subscribers.size() || n < 0 || n > 1000) throw std::invalid_argument(wait_subscribers);
      params.wait_subscribers = n;
    } catch (const std::exception&) {
      throw InputError(where, "--wait-subscribers", 0, "needs an integer in [0, 1000], got '" + wait_subscribers + "'");
    }
  }
  if (stay) params.stay = true;
  topics.apply(params.topics);
}

}  // namespace curvetrack::replay
