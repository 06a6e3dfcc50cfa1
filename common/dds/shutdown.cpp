#include "dds/shutdown.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace curvetrack::dds {

namespace {

struct State {
  std::mutex mutex;
  std::condition_variable cv;
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};
  std::vector<std::function<void()>> on_shutdown;
  std::vector<std::function<void()>> on_hangup;
  bool installed = false;
};

State& state()
{
  static State s;
  return s;
}

void fire_shutdown(int sig)
{
  State& s = state();
  std::vector<std::function<void()>> callbacks;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.requested.exchange(true)) return;
    s.signal = sig;
    callbacks = s.on_shutdown;
  }
  s.cv.notify_all();
  for (auto& fn : callbacks) fn();
}

}  // namespace

void Shutdown::install()
{
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.installed) return;
  s.installed = true;
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    for (;;) {
      int sig = 0;
      if (sigwait(&set, &sig) != 0) continue;
      if (sig == SIGHUP) {
        std::vector<std::function<void()>> callbacks;
        {
          std::lock_guard<std::mutex> lock(state().mutex);
          callbacks = state().on_hangup;
        }
        if (callbacks.empty()) fire_shutdown(sig);  // default SIGHUP meaning: terminate
        for (auto& fn : callbacks) fn();
        continue;
      }
      if (state().requested.load()) _exit(130);  // second signal: the user insists
      fire_shutdown(sig);
    }
  }).detach();
}

bool Shutdown::requested() { return state().requested.load(); }

void Shutdown::request() { fire_shutdown(0); }

bool Shutdown::wait_for(std::chrono::milliseconds timeout)
{
  State& s = state();
  std::unique_lock<std::mutex> lock(s.mutex);
  return s.cv.wait_for(lock, timeout, [&] { return s.requested.load(); });
}

void Shutdown::wait()
{
  State& s = state();
  std::unique_lock<std::mutex> lock(s.mutex);
  s.cv.wait(lock, [&] { return s.requested.load(); });
}

void Shutdown::on_shutdown(std::function<void()> fn)
{
  State& s = state();
  bool already = false;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    already = s.requested.load();
    if (!already) s.on_shutdown.push_back(fn);
  }
  if (already) fn();
}

void Shutdown::on_hangup(std::function<void()> fn)
{
  std::lock_guard<std::mutex> lock(state().mutex);
  state().on_hangup.push_back(std::move(fn));
}

int Shutdown::signal_number() { return state().signal.load(); }

}  // namespace curvetrack::dds
