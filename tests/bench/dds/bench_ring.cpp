// bench_dds_ring: a raw Fast DDS ring of three processes forwarding one VehicleState sample (the
// lockstep loop's state, same type and size) through our DDS layer, on the services' default
// profile: process 0 writes ring/hop0, process 1 forwards it to ring/hop1, process 2 to ring/hop2,
// and process 0 writes the next round when the sample comes back. The yardstick of the lockstep
// loop's hops (tests/bench/dds/ring_vs_loop.sh prints both side by side). Not run by ctest.
//
//   bench_dds_ring [--rounds N] [--qos reliable|best_effort] [--dds-profile FILE]
//
// reliable: the state's QoS (reliable, transient_local, keep_last 10); best_effort: the sensors'
// (best effort, keep_last 5) — a lost sample is sent again after 100 ms and counted. Prints
// "qos: ..., rounds: N, wall: S, rounds_per_second: R, resent: K". ROS_DOMAIN_ID picks the domain.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "curvetrack_msgs/VehicleState.h"
#include "dds/node.hpp"

namespace dds = curvetrack::dds;
namespace msg = curvetrack_msgs::msg;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  long rounds = 20000;
  std::string qos = "reliable";
  std::string profile;
  int role = -1;  // internal: 1 or 2 for a forwarding child
};

dds::QosPreset preset(const std::string& qos)
{
  return qos == "reliable" ? dds::QosPreset::reliable_durable(10) : dds::QosPreset::sensor();
}

std::string hop(int i) { return "ring/hop" + std::to_string(i); }

dds::Node make_node(const Options& o, int role)
{
  dds::NodeOptions n;
  n.name = "ring" + std::to_string(role);
  n.ns = "/bench";
  n.profile_file = o.profile;
  return dds::Node(n);
}

// Processes 1 and 2: forward every sample of hop(role - 1) to hop(role) until stdin closes.
int forward(const Options& o)
{
  dds::Node node = make_node(o, o.role);
  auto pub = node.create_publisher<msg::VehicleState>(hop(o.role), preset(o.qos));
  dds::Publisher<msg::VehicleState>* out = pub.get();
  auto sub = node.create_subscription<msg::VehicleState>(
      hop(o.role - 1), preset(o.qos), [out](const msg::VehicleState& m, const dds::MessageInfo&) { out->publish(m); });
  char c;
  while (::read(STDIN_FILENO, &c, 1) > 0) {}
  return 0;
}

int lead(const Options& o, const char* self)
{
  // The forwarders, each with a pipe as stdin: closing it ends them.
  std::vector<pid_t> children;
  std::vector<int> pipes;
  for (int role = 1; role <= 2; ++role) {
    int fds[2];
    if (::pipe(fds) != 0) return 1;
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(fds[0], STDIN_FILENO);
      ::close(fds[1]);
      const std::string r = std::to_string(role);
      std::vector<const char*> argv{self, "--role", r.c_str(), "--qos", o.qos.c_str()};
      if (!o.profile.empty()) {
        argv.push_back("--dds-profile");
        argv.push_back(o.profile.c_str());
      }
      argv.push_back(nullptr);
      ::execv(self, const_cast<char* const*>(argv.data()));
      std::_Exit(127);
    }
    ::close(fds[0]);
    children.push_back(pid);
    pipes.push_back(fds[1]);
  }
  int rc = 0;
  {
    dds::Node node = make_node(o, 0);
    auto pub = node.create_publisher<msg::VehicleState>(hop(0), preset(o.qos));
    std::mutex mutex;
    std::condition_variable cv;
    long returned = -1;
    auto sub = node.create_subscription<msg::VehicleState>(
        hop(2), preset(o.qos), [&](const msg::VehicleState& m, const dds::MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex);
          returned = std::max<long>(returned, static_cast<long>(m.header().stamp().sec()));
          cv.notify_all();
        });
    if (!pub->wait_for_subscribers(1, std::chrono::seconds(20)) ||
        !sub->wait_for_publishers(1, std::chrono::seconds(20))) {
      std::fprintf(stderr, "bench_dds_ring: the ring did not match within 20 s\n");
      rc = 1;
    } else {
      msg::VehicleState s;
      s.x(1.0);
      s.covariance().fill(0.5);  // a full sample, as the sim's
      long resent = 0;
      const long warmup = std::min<long>(500, o.rounds / 10);
      Clock::time_point start = Clock::now();
      for (long round = 0; round < warmup + o.rounds && rc == 0; ++round) {
        if (round == warmup) {
          start = Clock::now();
          resent = 0;  // the warm-up's (matching still completing on the far side of the ring)
        }
        s.header().stamp().sec(static_cast<std::int32_t>(round));
        pub->publish(s);
        std::unique_lock<std::mutex> lock(mutex);
        int waits = 0;
        while (returned < round) {
          if (cv.wait_for(lock, std::chrono::milliseconds(100)) == std::cv_status::timeout && returned < round) {
            if (++waits > 50) {
              std::fprintf(stderr, "bench_dds_ring: round %ld never came back\n", round);
              rc = 1;
              break;
            }
            ++resent;  // best effort: lost on the way
            lock.unlock();
            pub->publish(s);
            lock.lock();
          }
        }
      }
      const double wall = std::chrono::duration<double>(Clock::now() - start).count();
      if (rc == 0)
        std::printf("qos: %s, rounds: %ld, wall: %.3f, rounds_per_second: %.0f, resent: %ld\n", o.qos.c_str(), o.rounds,
                    wall, static_cast<double>(o.rounds) / wall, resent);
    }
  }
  for (int fd : pipes) ::close(fd);
  for (pid_t pid : children) ::waitpid(pid, nullptr, 0);
  return rc;
}

}  // namespace

int main(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--rounds" && has_value)
      o.rounds = std::atol(argv[++i]);
    else if (a == "--qos" && has_value)
      o.qos = argv[++i];
    else if (a == "--dds-profile" && has_value)
      o.profile = argv[++i];
    else if (a == "--role" && has_value)
      o.role = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_dds_ring [--rounds N] [--qos reliable|best_effort] [--dds-profile FILE]\n");
      return 2;
    }
  }
  if (o.rounds <= 0 || (o.qos != "reliable" && o.qos != "best_effort") || o.role == 0 || o.role > 2) {
    std::fprintf(stderr, "bench_dds_ring: --rounds must be > 0 and --qos reliable or best_effort\n");
    return 2;
  }
  try {
    return o.role > 0 ? forward(o) : lead(o, "/proc/self/exe");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dds_ring: %s\n", e.what());
    return 1;
  }
}
