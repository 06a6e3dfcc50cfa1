// Recorder throughput and cost:
//  - BM_RecordingWriter: the file side alone (MCAP chunks, index) for VehicleState-sized payloads.
//  - BM_RecorderPipeline: a synthetic publisher (reliable VehicleState) -> the recorder's raw
//    reader -> RecordingWriter, in one process (Fast DDS intra-process delivery), zero loss checked.
//  - BM_RecorderProcessCpu: the real curvetrack-recorder process recording 5 topics at 50 Hz
//    published by this process; reports the recorder's CPU share (utime+stime / wall).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/message_pubsub_types.hpp"
#include "dds/message_types.hpp"
#include "dds/node.hpp"
#include "dds/raw_endpoint.hpp"
#include "recorder/recording_writer.hpp"
#include "support/process.hpp"
#include "support/sample_messages.hpp"

namespace {

using namespace curvetrack;
using namespace std::chrono_literals;
using curvetrack_msgs::msg::VehicleState;

std::vector<std::uint8_t> payload_of(const VehicleState& msg)
{
  curvetrack_msgs::msg::VehicleStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(4096);
  type.serialize(const_cast<VehicleState*>(&msg), &payload);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

void BM_RecordingWriter(benchmark::State& state)
{
  const std::string dir = test::make_temp_dir("bench-recorder");
  const auto bytes = payload_of(test::make_sample<VehicleState>(1));
  std::uint64_t n = 0;
  {
    recorder::RecordingWriter w(dir + "/w.mcap", mcap::WriterOptions{});
    const auto ch = w.add_topic("/uav1/state", "rt/uav1/state", dds::MessageTraits<VehicleState>::kTypeName,
                                dds::QosPreset::reliable(10));
    for (auto _ : state) {
      w.write(ch, bytes.data(), bytes.size(), 1000 + n, 1000 + n);
      ++n;
    }
    w.close();
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.SetBytesProcessed(static_cast<int64_t>(n * bytes.size()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecordingWriter);

void BM_RecorderPipeline(benchmark::State& state)
{
  const std::string dir = test::make_temp_dir("bench-recorder");
  const int per_iteration = static_cast<int>(state.range(0));
  dds::Node pub_node(dds::NodeOptions{"bench_pub", "/bench", test::test_domain_id(), ""});
  dds::Node rec_node(dds::NodeOptions{"bench_rec", "/", test::test_domain_id(), ""});
  recorder::RecordingWriter file(dir + "/p.mcap", mcap::WriterOptions{});
  const auto ch = file.add_topic("/bench/state", "rt/bench/state", dds::MessageTraits<VehicleState>::kTypeName,
                                 dds::QosPreset::reliable(10));
  std::mutex mutex;
  std::condition_variable cv;
  dds::RawSubscription sub(rec_node, "/bench/state", dds::MessageTraits<VehicleState>::kTypeName,
                           dds::QosPreset::reliable(1000), [&](const dds::RawMessage& m, const dds::MessageInfo& info) {
                             file.write(ch, m.bytes.data(), m.bytes.size(), info.reception_timestamp_ns,
                                        info.source_timestamp_ns);
                             cv.notify_all();
                           });
  auto pub = pub_node.create_publisher<VehicleState>("state", dds::QosPreset::reliable(1000));
  pub->wait_for_subscribers(1, 10s);
  sub.wait_for_publishers(1, 10s);
  const VehicleState msg = test::make_sample<VehicleState>(2);
  std::uint64_t sent = 0;
  for (auto _ : state) {
    for (int k = 0; k < per_iteration; ++k) {
      pub->publish(msg);
      ++sent;
    }
    std::unique_lock<std::mutex> lock(mutex);
    if (!cv.wait_for(lock, 20s, [&] { return file.written() >= sent; })) {
      state.SkipWithError("the recorder lost samples");
      break;
    }
  }
  if (file.written() != sent || sub.lost_count() != 0) state.SkipWithError("not every published sample was written");
  state.SetItemsProcessed(static_cast<int64_t>(sent));
  state.SetBytesProcessed(static_cast<int64_t>(sent * payload_of(msg).size()));
  state.counters["lost"] = static_cast<double>(sent - file.written());
  file.close();
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecorderPipeline)->Arg(1000)->UseRealTime()->Unit(benchmark::kMillisecond);

double cpu_seconds(pid_t pid)
{
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stod(f);
    if (i == 15) stime = std::stod(f);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

void BM_RecorderProcessCpu(benchmark::State& state)
{
  const std::string dir = test::make_temp_dir("bench-recorder");
  const double seconds = 5.0;
  for (auto _ : state) {
    test::ChildProcess recorder({test::bin("curvetrack-recorder"), "-o", dir + "/cpu.mcap", "--namespaces", "/cpu"});
    recorder.wait_for_output("writing", 20s);
    dds::Node node(dds::NodeOptions{"bench_sim", "/cpu", test::test_domain_id(), ""});
    auto state_pub = node.create_publisher<VehicleState>("state", dds::QosPreset::reliable(10));
    auto cmd_pub = node.create_publisher<curvetrack_msgs::msg::ControlCommand>("control/command", dds::QosPreset::reliable(10));
    auto track_pub = node.create_publisher<curvetrack_msgs::msg::TrackingStatus>("control/tracking", dds::QosPreset::sensor());
    auto truth_pub = node.create_publisher<curvetrack_msgs::msg::SimTruth>("sim/truth", dds::QosPreset::sensor());
    auto imu_pub = node.create_publisher<curvetrack_msgs::msg::Imu>("sensors/imu", dds::QosPreset::sensor());
    for (dds::WriterEndpoint* w : {static_cast<dds::WriterEndpoint*>(state_pub.get()),
                                   static_cast<dds::WriterEndpoint*>(cmd_pub.get()),
                                   static_cast<dds::WriterEndpoint*>(track_pub.get()),
                                   static_cast<dds::WriterEndpoint*>(truth_pub.get()),
                                   static_cast<dds::WriterEndpoint*>(imu_pub.get())})
      w->wait_for_subscribers(1, 20s);
    const double cpu0 = cpu_seconds(recorder.pid());
    const auto t0 = std::chrono::steady_clock::now();
    int k = 0;
    for (auto next = t0; std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(seconds); ++k) {
      state_pub->publish(test::make_sample<VehicleState>(k));
      cmd_pub->publish(test::make_sample<curvetrack_msgs::msg::ControlCommand>(k));
      track_pub->publish(test::make_sample<curvetrack_msgs::msg::TrackingStatus>(k));
      truth_pub->publish(test::make_sample<curvetrack_msgs::msg::SimTruth>(k));
      imu_pub->publish(test::make_sample<curvetrack_msgs::msg::Imu>(k));
      next += 20ms;  // 50 Hz
      std::this_thread::sleep_until(next);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds(recorder.pid()) - cpu0;
    const std::string expected = "received " + std::to_string(5 * k) + " written " + std::to_string(5 * k) + "\n";
    if (!recorder.wait_for_output(expected, 10s)) state.SkipWithError(("recorder did not write every sample: " + recorder.output()).c_str());
    recorder.signal(SIGINT);
    recorder.wait_for_exit(20s);
    state.counters["recorder_cpu_percent"] = 100.0 * cpu / wall;
    state.counters["messages"] = 5.0 * k;
    state.SetIterationTime(wall);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecorderProcessCpu)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
