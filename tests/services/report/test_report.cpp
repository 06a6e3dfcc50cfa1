// curvetrack-report end to end: recordings written with mcap::Writer and serialised with the
// generated PubSubTypes, the real executable run on them, and its report.md, metrics.csv and SVG
// figures checked; bad input exits with code 2 and names the file, offset or topic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "curvetrack_msgs/ControlCommandPubSubTypes.h"
#include "curvetrack_msgs/LearnerStatusPubSubTypes.h"
#include "curvetrack_msgs/PathPubSubTypes.h"
#include "curvetrack_msgs/PolicyPubSubTypes.h"
#include "curvetrack_msgs/SimTruthPubSubTypes.h"
#include "curvetrack_msgs/TrackingStatusPubSubTypes.h"
#include "recording_builder.hpp"
#include "report/report.hpp"
#include "report/report_params.hpp"
#include "support/process.hpp"
#include "xml_check.hpp"

namespace curvetrack::test {
namespace {

namespace msg = curvetrack_msgs::msg;

constexpr double kDt = 0.125;  // 8 Hz: binary-exact sample times

// A flight whose metrics are known: y_e = y0 exp(-t/4) plus a 3 m bump at t in [30, 31] (while the
// VTP passes the path's curvature change at s = 600), x_e = 0.5, psi_e = 0.1, cost rate 2,
// u_tilde = (1, 0); commands (14, 0.1) except three outside the box 10 <= u_v <= 18, |u_w| <= 0.6.
struct FlightSpec {
  std::string ns = "/uav1";
  std::string controller = "irl";
  double y0 = 10.0;
  double duration = 60.0;
  bool tracking = true, command = true, path = true, truth = true;
  int second_episode_from = -1;  // sample index where episode 1 starts (-1: one episode)
  bool stamped = true;           // false: every header stamp 0 (only the MCAP log times tell the time)
  double sink_rate = 0.0;        // truth z = 100 - sink_rate t (altitude_command 100)
  int crash_at = -1;             // truth sample flagged crashed; nothing is written after it
  int gap_from = -1, gap_to = -1;  // samples [gap_from, gap_to) of tracking and truth are missing
  int truth_from = 0;              // truth samples before this one are missing (a recorder that matched late)
  bool ros2msg = false;            // schemas as `curvetrack-recorder --schema-encoding ros2msg` writes them
};

void write_flight(const std::string& file, const FlightSpec& spec)
{
  RecordingBuilder rec(file, spec.ros2msg);
  if (spec.path) {
    msg::Path path;
    path.header().stamp(stamp_of(0.0));
    path.path_id(3);
    path.closed(false);
    path.v_d(19.0);
    path.length(1200.0);
    msg::InputBox box;
    box.v_min(10.0);
    box.v_max(18.0);
    box.w_max(0.6);
    path.box(box);
    double x = 0.0, y = 0.0, psi = 0.0;
    for (int i = 0; i <= 1200; ++i) {  // straight to s = 600, then a left arc of radius 200
      const double kappa = i < 600 ? 0.0 : 0.005;
      msg::PathSample s;
      s.s(i);
      s.x(x);
      s.y(y);
      s.psi(psi);
      s.kappa(kappa);
      path.samples().push_back(s);
      x += std::cos(psi);
      y += std::sin(psi);
      psi += kappa;
    }
    rec.write<msg::PathPubSubType>(spec.ns + "/mission/path", "curvetrack_msgs::msg::Path", path, 0.0);
  }
  const int n = static_cast<int>(spec.duration / kDt);
  std::uint64_t clipped = 0;
  for (int i = 0; i <= n; ++i) {
    if (spec.crash_at >= 0 && i > spec.crash_at) break;
    const double t = i * kDt;
    const double stamp = spec.stamped ? t : 0.0;
    const bool in_gap = i >= spec.gap_from && i < spec.gap_to;
    const std::uint32_t episode = spec.second_episode_from >= 0 && i >= spec.second_episode_from ? 1 : 0;
    const double y_e = spec.y0 * std::exp(-t / 4.0) + (i >= 240 && i <= 248 ? 3.0 : 0.0);
    if (spec.tracking && !in_gap) {
      msg::TrackingStatus k;
      k.header().stamp(stamp_of(stamp));
      k.path_id(3);
      k.x_e(0.5);
      k.y_e(y_e);
      k.psi_e(0.1);
      k.s(19.0 * t);
      k.x_d(19.0 * t);
      k.y_d(0.0);
      k.psi_d(0.0);
      k.u_bar_v(19.0);
      k.u_tilde_v(1.0);
      k.u_tilde_w(0.0);
      k.cost_rate(2.0);
      rec.write<msg::TrackingStatusPubSubType>(spec.ns + "/control/tracking", "curvetrack_msgs::msg::TrackingStatus", k, t);
    }
    double u_v = 14.0, u_w = 0.1;
    if (i == 10) u_v = 9.0;
    if (i == 20) u_w = 0.7;
    if (i == 30) u_v = 18.5;
    if (spec.command) {
      msg::ControlCommand c;
      c.header().stamp(stamp_of(stamp));
      c.state_stamp(stamp_of(stamp));
      c.u_v(u_v);
      c.u_w(u_w);
      c.controller(spec.controller);
      c.episode(episode);
      rec.write<msg::ControlCommandPubSubType>(spec.ns + "/control/command", "curvetrack_msgs::msg::ControlCommand", c, t);
    }
    if (spec.truth && !in_gap && i >= spec.truth_from) {
      msg::SimTruth s;
      s.header().stamp(stamp_of(stamp));
      s.episode(episode);
      s.x(19.0 * t);
      s.y(y_e);
      s.z(100.0 - spec.sink_rate * t);
      s.altitude_command(100.0);
      s.crashed(i == spec.crash_at);
      s.u_v(std::min(18.0, std::max(10.0, u_v)));
      s.clipped_commands(clipped);
      rec.write<msg::SimTruthPubSubType>(spec.ns + "/sim/truth", "curvetrack_msgs::msg::SimTruth", s, t);
    }
    if (i == 10 || i == 20 || i == 30) ++clipped;  // seen in the next truth sample
  }
  rec.close();
}

// A learning recording: policy versions 1..5 (iterations 0..4) with 9 weights, and learner status.
void write_training(const std::string& file)
{
  RecordingBuilder rec(file);
  for (std::uint32_t k = 0; k < 5; ++k) {
    msg::Policy p;
    p.header().stamp(stamp_of(10.0 * k));
    p.version(k + 1);
    p.iteration(k);
    p.basis("paper9");
    for (int i = 0; i < 9; ++i) p.weights().push_back(0.1 * (i + 1) + 0.5 / (k + 1));
    rec.write<msg::PolicyPubSubType>("/uav1/learning/policy", "curvetrack_msgs::msg::Policy", p, 10.0 * k);
    msg::LearnerStatus status;
    status.phase(k == 4 ? "converged" : "collecting");
    status.iteration(k);
    status.policy_version(k + 1);
    rec.write<msg::LearnerStatusPubSubType>("/learner/status", "curvetrack_msgs::msg::LearnerStatus", status, 10.0 * k);
  }
  rec.close();
}

struct Result {
  int code = -1;
  std::string out, err;
};

Result run_report(const std::vector<std::string>& args)
{
  std::vector<std::string> argv = {bin("curvetrack-report")};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv);
  const auto code = p.wait_for_exit(std::chrono::seconds(60));
  Result r;
  r.code = code ? *code : -1;
  r.out = p.output();
  r.err = p.errors();
  return r;
}

std::string read_text(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& line, char sep)
{
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

// metrics.csv as label -> column -> text.
std::map<std::string, std::map<std::string, std::string>> read_csv(const std::string& path)
{
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = split(line, ',');
    EXPECT_EQ(fields.size(), header.size()) << line;
    auto& row = rows[fields.at(0)];
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column)
{
  const auto found = row.find(column);
  if (found == row.end()) ADD_FAILURE() << "no column " << column;
  return found == row.end() || found->second.empty() ? NAN : std::stod(found->second);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::size_t> polyline_sizes(const std::string& svg_path)
{
  const std::string svg = read_text(svg_path);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg_path;
  EXPECT_EQ(xml_problem(svg), "") << svg_path;
  std::vector<std::size_t> sizes;
  for (const auto& points : polyline_points(svg)) sizes.push_back(point_count(points));
  return sizes;
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("curvetrack-report-test"); }
  // CURVETRACK_KEEP_TEST_FILES=1 keeps the recordings and reports, to look at them.
  void TearDown() override
  {
    if (std::getenv("CURVETRACK_KEEP_TEST_FILES")) std::cerr << "kept " << dir_ << "\n";
    else std::filesystem::remove_all(dir_);
  }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

TEST_F(ReportTest, ReportsTheKnownMetricsOfAFlight)
{
  write_flight(file("flight.mcap"), {});
  const auto r = run_report({file("flight.mcap"), "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;

  auto rows = read_csv(file("out/metrics.csv"));
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows.count("irl"), 1u) << "the label comes from ControlCommand.controller";
  const auto& m = rows["irl"];
  EXPECT_EQ(m.at("controller"), "irl");
  EXPECT_NEAR(number(m, "duration_s"), 60.0, 1e-6);
  EXPECT_EQ(number(m, "tracking_samples"), 481);
  EXPECT_NEAR(number(m, "along_track_rmse_m"), 0.5, 1e-9);
  EXPECT_NEAR(number(m, "heading_rmse_rad"), 0.1, 1e-9);
  EXPECT_NEAR(number(m, "cost_J"), 120.0, 1e-6);
  EXPECT_NEAR(number(m, "control_effort"), 60.0, 1e-6);
  EXPECT_NEAR(number(m, "convergence_time_s"), 6.5, 1e-6);  // 10 exp(-t/4) < 2 from t = 6.44; next sample 6.5
  EXPECT_EQ(number(m, "commands"), 481);
  EXPECT_EQ(number(m, "commands_outside_box"), 3);
  EXPECT_EQ(number(m, "sim_clipped_commands"), 3);
  EXPECT_EQ(number(m, "curvature_change_points"), 1);
  EXPECT_NEAR(number(m, "max_abs_cross_track_near_curvature_changes_m"), 3.0 + 10.0 * std::exp(-30.0 / 4.0), 1e-3);
  // After 20 s: the exponential's tail (integral 100 exp(-t/2) over [20, 60] ~ 0.009) and the bump
  // (9 m^2 for 1 s, 4.5 m^2 x 0.125 s at each edge): sqrt(10.134 / 40).
  EXPECT_NEAR(number(m, "cross_track_rmse_m"), std::sqrt(10.134 / 40.0), 2e-3);
  EXPECT_GT(number(m, "cross_track_rmse_all_m"), number(m, "cross_track_rmse_m"));

  const std::string md = read_text(file("out/report.md"));
  EXPECT_TRUE(contains(md, "| irl | irl | 60.0 |")) << md;
  EXPECT_TRUE(contains(md, "| 3 / 481 | 3 | 6.50 |")) << md;
  for (const char* svg : {"trajectories.svg", "tracking_errors.svg", "control_inputs.svg"})
    EXPECT_TRUE(contains(md, std::string("](") + svg + ")")) << svg;

  // The path (1201 samples) and the flown trajectory (481 truth samples).
  EXPECT_EQ(polyline_sizes(file("out/trajectories.svg")), (std::vector<std::size_t>{1201, 481}));
  // y_e and psi_e, plus the two dashed band lines.
  EXPECT_EQ(polyline_sizes(file("out/tracking_errors.svg")), (std::vector<std::size_t>{481, 2, 2, 481}));
  // u_v with v_min, v_max; u_w with +-w_max.
  EXPECT_EQ(polyline_sizes(file("out/control_inputs.svg")), (std::vector<std::size_t>{481, 2, 2, 481, 2, 2}));
  EXPECT_FALSE(std::filesystem::exists(file("out/weights_irl.svg")));  // no policy history
}

TEST_F(ReportTest, ReadsRos2msgRecordingsAsItReadsOmgidlOnes)
{
  write_flight(file("omgidl.mcap"), {});
  FlightSpec spec;
  spec.ros2msg = true;
  write_flight(file("ros2msg.mcap"), spec);
  const auto a = run_report({file("omgidl.mcap"), "--out", file("omgidl")});
  ASSERT_EQ(a.code, 0) << a.out << a.err;
  const auto b = run_report({file("ros2msg.mcap"), "--out", file("ros2msg")});
  ASSERT_EQ(b.code, 0) << b.out << b.err;
  auto omgidl = read_csv(file("omgidl/metrics.csv"));
  auto ros2msg = read_csv(file("ros2msg/metrics.csv"));
  ASSERT_EQ(ros2msg.count("irl"), 1u);
  EXPECT_EQ(number(ros2msg["irl"], "tracking_samples"), 481) << "the channels were found by their ROS 2 type names";
  omgidl["irl"].erase("file");
  ros2msg["irl"].erase("file");
  EXPECT_EQ(ros2msg, omgidl);
}

TEST_F(ReportTest, ComparesRunsAndDrawsTheWeightHistoryOfATrainingRecording)
{
  write_flight(file("learned.mcap"), {});
  FlightSpec bs;
  bs.controller = "bs";
  bs.y0 = 20.0;
  write_flight(file("bs.mcap"), bs);
  write_training(file("training.mcap"));
  const auto r = run_report({file("learned.mcap"), file("bs.mcap"), file("training.mcap"), "--label", "irl", "--label",
                             "bs", "--label", "training", "--out", file("paper"), "--title", "Paper experiment"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;

  auto rows = read_csv(file("paper/metrics.csv"));
  ASSERT_EQ(rows.size(), 2u);  // no row for the training recording
  EXPECT_EQ(rows["bs"].at("controller"), "bs");
  // 20 exp(-t/4) < 2 from t = 9.21: the next sample is 9.25.
  EXPECT_NEAR(number(rows["bs"], "convergence_time_s"), 9.25, 1e-6);
  EXPECT_NEAR(number(rows["irl"], "convergence_time_s"), 6.5, 1e-6);

  const std::string md = read_text(file("paper/report.md"));
  EXPECT_EQ(md.rfind("# Paper experiment\n", 0), 0u);
  EXPECT_TRUE(contains(md, "| irl | irl |"));
  EXPECT_TRUE(contains(md, "| bs | bs |"));
  EXPECT_FALSE(contains(md, "| training |"));
  EXPECT_TRUE(contains(md, "**training**")) << md;
  EXPECT_TRUE(contains(md, "5 policy versions")) << md;
  EXPECT_TRUE(contains(md, "last: phase 'converged', iteration 4, policy version 5")) << md;
  EXPECT_TRUE(contains(md, "](weights_training.svg)")) << md;
  // Recordings are named relative to the report's folder, never by a machine path.
  EXPECT_TRUE(contains(md, "- **irl** — `../learned.mcap`")) << md;
  EXPECT_TRUE(contains(md, "- **training** — `../training.mcap`")) << md;
  EXPECT_FALSE(contains(md, dir_)) << md;
  EXPECT_EQ(rows["bs"].at("file"), "../bs.mcap");

  // Nine weights over five iterations, and ||delta W|| over the four steps.
  const auto sizes = polyline_sizes(file("paper/weights_training.svg"));
  ASSERT_EQ(sizes.size(), 10u);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(sizes[i], 5u);
  EXPECT_EQ(sizes[9], 4u);
  // Both flights over the one path.
  EXPECT_EQ(polyline_sizes(file("paper/trajectories.svg")), (std::vector<std::size_t>{1201, 481, 481}));
}

TEST_F(ReportTest, ReportsTheLastEpisodeOfARecording)
{
  FlightSpec spec;
  spec.second_episode_from = 80;  // episode 1 from t = 10 s
  write_flight(file("episodes.mcap"), spec);
  const auto r = run_report({file("episodes.mcap"), "--out", file("out"), "--convergence-window", "5"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  auto rows = read_csv(file("out/metrics.csv"));
  ASSERT_EQ(rows.count("irl"), 1u);
  EXPECT_EQ(rows["irl"].at("episode"), "1");
  EXPECT_NEAR(number(rows["irl"], "duration_s"), 50.0, 1e-6);
  EXPECT_EQ(number(rows["irl"], "tracking_samples"), 401);
  EXPECT_EQ(number(rows["irl"], "commands_outside_box"), 0);  // the three were in episode 0
  EXPECT_EQ(number(rows["irl"], "sim_clipped_commands"), 0);
  EXPECT_NEAR(number(rows["irl"], "cost_J"), 100.0, 1e-6);
  EXPECT_TRUE(contains(read_text(file("out/report.md")), "reported: episode 1")) << read_text(file("out/report.md"));
}

TEST_F(ReportTest, UnstampedMessagesFallBackToReceiveTimes)
{
  FlightSpec spec;
  spec.stamped = false;
  write_flight(file("unstamped.mcap"), spec);
  const auto r = run_report({file("unstamped.mcap"), "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  auto row = read_csv(file("out/metrics.csv"))["irl"];
  EXPECT_NEAR(number(row, "duration_s"), 60.0, 1e-6);
  EXPECT_EQ(number(row, "tracking_samples"), 481);
  EXPECT_NEAR(number(row, "convergence_time_s"), 6.5, 1e-6);
  EXPECT_EQ(number(row, "commands_outside_box"), 3);
  EXPECT_TRUE(contains(read_text(file("out/report.md")), "receive times are used"));
}

TEST_F(ReportTest, ReportsTheAltitudeAndACrash)
{
  FlightSpec spec;
  spec.sink_rate = 2.0;  // from 100 m down at 2 m/s
  spec.crash_at = 320;   // t = 40 s, z = 20 m
  write_flight(file("sinking.mcap"), spec);
  write_flight(file("level.mcap"), {});
  const auto r = run_report(
      {file("sinking.mcap"), file("level.mcap"), "--label", "sinking", "--label", "level", "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  auto rows = read_csv(file("out/metrics.csv"));
  const auto& sink = rows["sinking"];
  EXPECT_NEAR(number(sink, "min_z_m"), 20.0, 1e-9);
  // RMS of 2 t over [0, 40] s: 2 x 40 / sqrt(3) (the trapezoid adds (2 x 0.125)^2 / 6 to the mean square).
  EXPECT_NEAR(number(sink, "altitude_rmse_m"), std::sqrt(6400.0 / 3.0 + 0.0625 / 6.0), 1e-6);
  EXPECT_EQ(sink.at("crashed"), "true");
  EXPECT_NEAR(number(sink, "crash_time_s"), 40.0, 1e-9);
  const auto& level = rows["level"];
  EXPECT_NEAR(number(level, "min_z_m"), 100.0, 1e-9);
  EXPECT_NEAR(number(level, "altitude_rmse_m"), 0.0, 1e-12);
  EXPECT_EQ(level.at("crashed"), "false");
  const std::string md = read_text(file("out/report.md"));
  EXPECT_TRUE(contains(md, "| 20.0 | 46.19 | **yes**, at t = 40.0 s |")) << md;
  EXPECT_TRUE(contains(md, "| 100.0 | 0.00 | no |")) << md;
  EXPECT_TRUE(contains(md, "CRASHED")) << md;
  EXPECT_TRUE(contains(md, "](altitude.svg)")) << md;
  const std::string svg = read_text(file("out/altitude.svg"));
  EXPECT_TRUE(contains(svg, "sinking (crashed at t = 40.0 s)")) << "the legend says so";
  EXPECT_TRUE(contains(svg, "commanded altitude"));
  EXPECT_TRUE(contains(svg, "ground"));
  // z of both runs, the commanded altitude and the ground line.
  EXPECT_EQ(polyline_sizes(file("out/altitude.svg")), (std::vector<std::size_t>{321, 481, 2, 2}));
}

TEST_F(ReportTest, GapsAreCountedPerTopicAndBreakTheFiguresLines)
{
  FlightSpec spec;
  spec.gap_from = 200;  // 25 s to 27.5 s: 20 tracking and truth samples lost
  spec.gap_to = 220;
  write_flight(file("gappy.mcap"), spec);
  const auto r = run_report({file("gappy.mcap"), "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  auto row = read_csv(file("out/metrics.csv"))["irl"];
  EXPECT_EQ(row.at("tracking_gaps"), "1");
  EXPECT_EQ(row.at("truth_gaps"), "1");
  EXPECT_EQ(row.at("command_gaps"), "0");
  const std::string md = read_text(file("out/report.md"));
  EXPECT_TRUE(contains(md, "/uav1/control/tracking: 1 gaps, about 20 of 481 samples missing")) << md;
  EXPECT_TRUE(contains(md, "/uav1/sim/truth: 1 gaps, about 20 of 481 samples missing")) << md;
  // The flown trajectory is two lines (200 + 261 samples), not one across the gap; commands are whole.
  EXPECT_EQ(polyline_sizes(file("out/trajectories.svg")), (std::vector<std::size_t>{1201, 200, 261}));
  EXPECT_EQ(polyline_sizes(file("out/tracking_errors.svg")), (std::vector<std::size_t>{200, 261, 2, 2, 200, 261}));
  EXPECT_EQ(polyline_sizes(file("out/control_inputs.svg")), (std::vector<std::size_t>{481, 2, 2, 481, 2, 2}));
}

// A recorder that matched the sim late holds the truth of the run's end only: the steps the loop
// flew before (its commands) are a gap of sim/truth, not a shorter run.
TEST_F(ReportTest, TruthThatStartsLateIsAGap)
{
  FlightSpec spec;
  spec.truth_from = 100;  // the first 12.5 s
  write_flight(file("late.mcap"), spec);
  const auto r = run_report({file("late.mcap"), "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  auto row = read_csv(file("out/metrics.csv"))["irl"];
  EXPECT_EQ(row.at("truth_gaps"), "1");
  EXPECT_EQ(row.at("tracking_gaps"), "0");
  EXPECT_EQ(row.at("command_gaps"), "0");
  const std::string md = read_text(file("out/report.md"));
  EXPECT_TRUE(contains(md, "/uav1/sim/truth: 1 gaps, about 100 of 481 samples missing")) << md;
}

TEST_F(ReportTest, LongRunsGiveSmallFigures)
{
  FlightSpec spec;
  spec.duration = 1000.0;  // 8001 samples per topic
  write_flight(file("long.mcap"), spec);
  const auto r = run_report({file("long.mcap"), "--out", file("out")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NEAR(number(read_csv(file("out/metrics.csv"))["irl"], "tracking_samples"), 8001, 0);
  for (const char* svg : {"trajectories.svg", "tracking_errors.svg", "control_inputs.svg"}) {
    for (std::size_t n : polyline_sizes(file("out/") + svg)) EXPECT_LE(n, 4000u) << svg;
    EXPECT_LT(std::filesystem::file_size(file("out/") + svg), 400'000u) << svg;
  }
}

TEST_F(ReportTest, BadRecordingsExitWithTwoAndSayWhatIsWrong)
{
  write_flight(file("good.mcap"), {});
  struct Case {
    std::string name;
    std::vector<std::string> args;
    std::vector<std::string> expected;  // in stderr
  };
  // A cut file, and a file that is no MCAP at all.
  {
    std::ifstream in(file("good.mcap"), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(file("cut.mcap"), std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    std::ofstream(file("text.mcap")) << "not a recording\n";
  }
  FlightSpec no_tracking;
  no_tracking.tracking = false;
  write_flight(file("no_tracking.mcap"), no_tracking);
  FlightSpec no_command;
  no_command.command = false;
  write_flight(file("no_command.mcap"), no_command);
  FlightSpec no_path;
  no_path.path = false;
  write_flight(file("no_path.mcap"), no_path);
  {
    RecordingBuilder rec(file("garbled.mcap"));
    rec.write_raw("/uav1/control/tracking", "curvetrack_msgs::msg::TrackingStatus", {0x00, 0x01, 0x00, 0x00, 0x07});
    rec.close();
  }
  {
    RecordingBuilder rec(file("wrong_type.mcap"));
    msg::SimTruth s;
    rec.write<msg::SimTruthPubSubType>("/uav1/control/tracking", "curvetrack_msgs::msg::SimTruth", s, 0.0);
    rec.close();
  }
  const std::vector<Case> cases = {
      {"missing file", {file("absent.mcap")}, {file("absent.mcap"), "cannot open"}},
      {"cut file", {file("cut.mcap")}, {file("cut.mcap"), "truncated MCAP at byte offset", "--recover"}},
      {"not mcap", {file("text.mcap")}, {file("text.mcap"), "byte offset 0"}},
      {"no tracking", {file("no_tracking.mcap")}, {file("no_tracking.mcap"), "no messages on /uav1/control/tracking"}},
      {"no command", {file("no_command.mcap")}, {"no messages on /uav1/control/command"}},
      {"no path", {file("no_path.mcap")}, {"no messages on /uav1/mission/path"}},
      {"garbled", {file("garbled.mcap")}, {"/uav1/control/tracking", "byte offset", "does not decode as TrackingStatus"}},
      {"wrong type", {file("wrong_type.mcap")}, {"type 'curvetrack_msgs::msg::SimTruth', expected"}},
      {"wrong ns", {file("good.mcap"), "--ns", "uav2"}, {"/uav2/control/tracking", "/uav1/control/tracking (481)", "wrong --ns?"}},
  };
  for (const auto& c : cases) {
    auto args = c.args;
    args.insert(args.end(), {"--out", file("out_" + std::to_string(&c - cases.data()))});
    const auto r = run_report(args);
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
    for (const auto& text : c.expected) EXPECT_TRUE(contains(r.err, text)) << c.name << ": no '" << text << "' in\n" << r.err;
  }
  // A good file after a bad one: nothing is reported.
  const auto r = run_report({file("good.mcap"), file("no_path.mcap"), "--out", file("partial")});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(std::filesystem::exists(file("partial/report.md")));
}

TEST_F(ReportTest, BadArgumentsExitWithTwo)
{
  write_flight(file("good.mcap"), {});
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{file("good.mcap")}, "--out: the output folder is required"},
      {{"--out", file("o")}, "no recording given"},
      {{file("good.mcap"), "--out", file("o"), "--label", "a", "--label", "b"}, "2 labels for 1 recordings"},
      {{file("good.mcap"), "--out", file("o"), "--convergence-window", "soon"}, "expected a number"},
      {{file("good.mcap"), "--out", file("o"), "--converge-band=-1"}, "converge_band must be > 0"},
      {{file("good.mcap"), "--out", file("o"), "--ns", "1bad"}, "--ns"},
      {{file("good.mcap"), "--out", file("o"), "--bogus"}, "unknown option"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = run_report(args);
    EXPECT_EQ(r.code, 2) << expected << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, expected)) << expected << "\n" << r.err;
  }
  EXPECT_EQ(run_report({"--help"}).code, 0);
  // An output folder that cannot be created (a file is in the way): exit 1, naming it.
  const auto r = run_report({file("good.mcap"), "--out", file("good.mcap") + "/sub"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, file("good.mcap") + "/sub")) << r.err;
}

TEST(ReportPaths, AreRelativeToTheReportFolder)
{
  EXPECT_EQ(report::path_from_report("/runs/a/irl.mcap", "/runs/a/report"), "../irl.mcap");
  EXPECT_EQ(report::path_from_report("/runs/a/report/x.mcap", "/runs/a/report/"), "x.mcap");
  EXPECT_EQ(report::path_from_report("/data/x.mcap", "/runs/a/report"), "../../../data/x.mcap");
  const std::string cwd = std::filesystem::current_path().string();
  EXPECT_EQ(report::path_from_report("rec/b.mcap", "out"), "../rec/b.mcap");
  EXPECT_EQ(report::path_from_report(cwd + "/rec/b.mcap", "out"), "../rec/b.mcap");
}

TEST(ReportParams, ParsesTheExperimentCommandLine)
{
  const auto p = report::ReportParams::parse({"learned.mcap", "plos.mcap", "training.mcap", "--label", "irl", "--label",
                                              "plos", "--label=training", "--out", "docs/results/paper", "--ns", "uav1",
                                              "--convergence-window", "30", "--corner-half-width=80"});
  EXPECT_EQ(p.files, (std::vector<std::string>{"learned.mcap", "plos.mcap", "training.mcap"}));
  EXPECT_EQ(p.labels, (std::vector<std::string>{"irl", "plos", "training"}));
  EXPECT_EQ(p.out_dir, "docs/results/paper");
  EXPECT_EQ(p.ns, "/uav1");
  EXPECT_EQ(p.metrics.convergence_window, 30.0);
  EXPECT_EQ(p.metrics.corner_half_width, 80.0);
  EXPECT_THROW(report::ReportParams::parse({"a.mcap", "--out"}), InputError);
}

}  // namespace
}  // namespace curvetrack::test
