// MCAP writer throughput (messages/s and bytes/s of payload) for recorder-like messages:
//   BM_WriteToDevNull    the writer's own cost (record framing, copies, chunk CRCs, data CRC);
//   BM_WriteToFile       the same plus write(2) of every 1 MiB chunk into a temporary file and the
//                        summary at close (page cache; no fsync);
//   BM_WriteFromThreads  several threads sharing one writer, as DDS listener threads do.
// Args: payload size [bytes] (200 B ~ a VehicleState, 4 KiB ~ a Path with samples).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "mcap/crc32.hpp"
#include "mcap/writer.hpp"

namespace {

using curvetrack::mcap::Writer;

std::vector<std::uint8_t> payload(std::size_t size)
{
  std::vector<std::uint8_t> p(size);
  for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::uint8_t>(i * 131 + 7);
  return p;
}

void BM_WriteToDevNull(benchmark::State& state)
{
  const auto data = payload(static_cast<std::size_t>(state.range(0)));
  Writer writer("/dev/null");
  const auto schema = writer.add_schema("curvetrack_msgs::msg::VehicleState", "omgidl", "struct VehicleState { double x; };");
  const auto channel = writer.add_channel(schema, "/uav1/state", "cdr", {{"reliability", "best_effort"}});
  std::uint64_t t = 0;
  for (auto _ : state) {
    writer.write(channel, static_cast<std::uint32_t>(t), t, t, data.data(), data.size());
    ++t;
  }
  writer.close();
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_WriteToDevNull)->Arg(200)->Arg(4096);

void BM_WriteToFile(benchmark::State& state)
{
  const auto data = payload(static_cast<std::size_t>(state.range(0)));
  const auto path = (std::filesystem::temp_directory_path() / ("bench_mcap_" + std::to_string(::getpid()) + ".mcap")).string();
  // One iteration = one 32 MiB recording, written and closed.
  const std::size_t per_file = (32u << 20) / data.size();
  for (auto _ : state) {
    Writer writer(path);
    const auto channel = writer.add_channel(0, "/uav1/state", "cdr");
    for (std::size_t i = 0; i < per_file; ++i) writer.write(channel, static_cast<std::uint32_t>(i), i, i, data.data(), data.size());
    writer.close();
    state.PauseTiming();
    std::filesystem::remove(path);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(per_file));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(per_file) * state.range(0));
}
BENCHMARK(BM_WriteToFile)->Arg(200)->Arg(4096)->Unit(benchmark::kMillisecond);

std::unique_ptr<Writer> shared_writer;
std::uint16_t shared_channels[8];

void BM_WriteFromThreads(benchmark::State& state)
{
  const auto data = payload(static_cast<std::size_t>(state.range(0)));
  if (state.thread_index() == 0) {
    shared_writer = std::make_unique<Writer>("/dev/null");
    for (int i = 0; i < state.threads(); ++i) shared_channels[i] = shared_writer->add_channel(0, "/t" + std::to_string(i), "cdr");
  }
  // Google Benchmark starts the timed loops of all threads together, after the set-up above.
  const auto channel_index = state.thread_index();
  std::uint64_t t = 0;
  for (auto _ : state) {
    shared_writer->write(shared_channels[channel_index], static_cast<std::uint32_t>(t), t, t, data.data(), data.size());
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
  // The timed loops end together too, so thread 0 may close the shared writer.
  if (state.thread_index() == 0) shared_writer.reset();
}
BENCHMARK(BM_WriteFromThreads)->Arg(200)->Threads(2)->UseRealTime();

}  // namespace

namespace {

// The checksum on the write path: every chunk is hashed twice (chunk CRC and data-section CRC).
void BM_Crc32(benchmark::State& state)
{
  const auto data = payload(1u << 20);
  for (auto _ : state) benchmark::DoNotOptimize(curvetrack::mcap::crc32(data.data(), data.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
}
BENCHMARK(BM_Crc32);

}  // namespace
