// In-process speed of the vehicle side: fixed-wing sim steps (autopilot + RK4 + gusts), sensors,
// and the EKF's predict + update.
#include <benchmark/benchmark.h>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "aircraft/sensors.hpp"
#include "estimation/tracking_ekf.hpp"

using namespace curvetrack;

// One 0.01 s sim step = one RK4 integration step with the autopilot and servos.
static void BM_FixedWingStep(benchmark::State& state)
{
  aircraft::FixedWingConfig c;
  c.turbulence = state.range(0) ? aircraft::DrydenParams::low_altitude_light() : aircraft::DrydenParams::none();
  aircraft::FixedWingVehicle v(c);
  std::int64_t i = 0;
  for (auto _ : state) {
    v.step(19.0, 0.2 * std::sin(0.01 * static_cast<double>(i++)), 0.01);
    benchmark::DoNotOptimize(v.truth());
    if (i % 60000 == 0) v.reset(aircraft::ResetState{});
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) ? "light turbulence" : "calm");
}
BENCHMARK(BM_FixedWingStep)->Arg(0)->Arg(1);

// A sim step plus the three sensors observing it.
static void BM_FixedWingStepWithSensors(benchmark::State& state)
{
  aircraft::FixedWingVehicle v;
  aircraft::GnssSensor gnss(aircraft::GnssParams{}, 1);
  aircraft::ImuSensor imu(aircraft::ImuParams{}, 2);
  aircraft::AirspeedSensor airspeed(aircraft::AirspeedParams{}, 3);
  for (auto _ : state) {
    v.step(19.0, 0.1, 0.01);
    const auto t = v.truth();
    gnss.observe(t);
    imu.observe(t);
    airspeed.observe(t);
    benchmark::DoNotOptimize(gnss.take_released(t.time));
    benchmark::DoNotOptimize(imu.take_released(t.time));
    benchmark::DoNotOptimize(airspeed.take_released(t.time));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FixedWingStepWithSensors);

// In-order IMU updates: predict 0.01 s + heading and yaw-rate updates.
static void BM_EkfPredictUpdateImu(benchmark::State& state)
{
  estimation::TrackingEkf ekf;
  ekf.process(estimation::GnssMeasurement{0.0, true, 0, 0, 19, 0, 0.5, 0.1});
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    benchmark::DoNotOptimize(ekf.process(estimation::ImuMeasurement{t, 0.0, 0.0, 0.01, 0.005}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EkfPredictUpdateImu);

// The realistic mix per 0.01 s: one IMU, an airspeed every 5th, a GNSS fix every 20th arriving
// 0.1 s late (so each fix rolls back and re-fuses ~12 measurements).
static void BM_EkfRealisticStreamWithLateGnss(benchmark::State& state)
{
  estimation::TrackingEkf ekf;
  ekf.process(estimation::GnssMeasurement{0.0, true, 0, 0, 19, 0, 0.5, 0.1});
  std::int64_t i = 0;
  for (auto _ : state) {
    ++i;
    const double t = 0.01 * static_cast<double>(i);
    ekf.process(estimation::ImuMeasurement{t, 0.0, 0.0, 0.01, 0.005});
    if (i % 5 == 0) ekf.process(estimation::AirspeedMeasurement{t, 19.0, 0.3});
    if (i % 20 == 0) ekf.process(estimation::GnssMeasurement{t - 0.1, true, 19.0 * (t - 0.1), 0, 19, 0, 0.5, 0.1});
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("items = 0.01 s of sensor data");
}
BENCHMARK(BM_EkfRealisticStreamWithLateGnss);
