// A typed subscription over one topic of the contract, in callback or take style.
#pragma once

#include <functional>

#include "dds/endpoint.hpp"
#include "dds/publisher.hpp"
#include "dds/sample_rules.hpp"

namespace curvetrack::dds {

namespace detail {
// Holds the callback in a base that is built before the reader exists and destroyed after it is
// gone, so a sample arriving during construction (e.g. a latched one) finds a callback.
template <class Msg>
struct CallbackHolder {
  std::function<void(const Msg&, const MessageInfo&)> callback;
};
}  // namespace detail

template <class Msg>
class Subscription : private detail::CallbackHolder<Msg>, public ReaderEndpoint {
 public:
  using Callback = std::function<void(const Msg&, const MessageInfo&)>;

  ~Subscription() override { stop_callbacks(); }  // before drain() would run on a ReaderEndpoint
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  // Take style (also usable alongside a callback, which then races for samples: don't).
  // Thread-safe. False if no sample is waiting. Samples that break a rule are dropped and
  // counted, as in callback style.
  bool take(Msg& out, MessageInfo* info = nullptr)
  {
    while (take_untyped(&out, info))
      if (passes_rules(out)) return true;
    return false;
  }

  // Blocks until a sample is waiting or the timeout passes.
  bool wait_for_message(std::chrono::milliseconds timeout) { return wait_for_data(timeout); }

 private:
  friend class Node;
  Subscription(std::shared_ptr<NodeCore> core, std::string topic, const QosPreset& qos, Callback callback)
      : detail::CallbackHolder<Msg>{std::move(callback)},
        ReaderEndpoint(std::move(core), std::move(topic), type_info<Msg>(), qos,
                       this->callback ? std::function<void()>([this] { drain(); }) : std::function<void()>{})
  {
    enable();  // now that drain() has a complete Subscription to run on
  }

  // A sample that breaks a rule of dds/sample_rules.hpp (a future stamp included) is dropped and
  // counted on its topic.
  bool passes_rules(const Msg& msg) noexcept
  {
    try {
      std::optional<SampleProblem> problem = sample_problem(msg);
      if (!problem) problem = future_stamp_problem(msg, system_now_ns());
      if (!problem) return true;
      reject_by_rule(problem->field, problem->why);
    } catch (...) {  // no memory for the message text
      reject_exception("rules");
    }
    return false;
  }

  // Runs on the listener thread (serialised by the base): hand every waiting sample over. No
  // sample may take the service down: one that breaks a rule is dropped and counted
  // (passes_rules), one whose callback throws too (reject_exception), and the next is handed over.
  void drain()
  {
    Msg msg;
    MessageInfo info;
    for (;;) {
      try {
        if (!take_untyped(&msg, &info)) return;
      } catch (...) {  // the middleware could not hand it over (e.g. no memory for a huge sequence)
        reject_exception("take");
        return;
      }
      if (!passes_rules(msg)) continue;
      try {
        this->callback(msg, info);
      } catch (...) {
        reject_exception("callback");
      }
    }
  }
};

}  // namespace curvetrack::dds
