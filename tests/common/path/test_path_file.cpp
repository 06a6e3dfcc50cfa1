#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include "path/feasibility.hpp"
#include "path/geodesy.hpp"
#include "path/path_file.hpp"

using curvetrack::InputBox;
using curvetrack::InputError;
using namespace curvetrack::path;

namespace {

const std::string kDeployPaths = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/";
const std::string kBadPaths = std::string(CURVETRACK_TEST_DATA_DIR) + "/paths/";

// Runs `load`, expects an InputError naming this file, key and line, with `detail` in its message.
void expect_input_error(const std::function<void()>& load, const std::string& file, const std::string& key, int line,
                        const std::string& detail)
{
  try {
    load();
    ADD_FAILURE() << "no InputError (expected " << key << " line " << line << ": " << detail << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_NE(std::string(e.what()).find(file + ":" + std::to_string(line) + ": "), std::string::npos) << e.what();
    }
  }
}

void expect_text_error(const std::string& yaml, const std::string& key, int line, const std::string& detail)
{
  expect_input_error([&] { parse_path_file(yaml, "test.yaml"); }, "test.yaml", key, line, detail);
}

const char* const kValidOpen =
    "frame: enu\n"
    "closed: false\n"
    "v_d: 19.0\n"
    "waypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n";

}  // namespace

TEST(PathFile, LoadsTheHilPathOfTable2)
{
  const PathFile hil = load_path_file(kDeployPaths + "hil.yaml");
  EXPECT_EQ(hil.name, "hil");
  EXPECT_EQ(hil.frame, PathFrame::kWgs84);
  EXPECT_TRUE(hil.path.closed());
  EXPECT_DOUBLE_EQ(hil.v_d, 15.0);
  EXPECT_DOUBLE_EQ(hil.origin_lat_deg, 34.0245);
  EXPECT_DOUBLE_EQ(hil.origin_lon_deg, 113.7068);
  ASSERT_EQ(hil.waypoints_enu.size(), 8u);
  EXPECT_NEAR(hil.waypoints_enu.front().norm(), 0.0, 1e-9);  // WP 1 is the origin
  EXPECT_NEAR(hil.waypoints_enu.back().norm(), 0.0, 1e-9);   // WP 8 = WP 1
  EXPECT_EQ(hil.path.control_points().size(), 7u);            // the closing repeat is dropped
  // WP 2 is 0.0043 deg north and 0.0036 deg west of WP 1.
  EXPECT_NEAR(hil.waypoints_enu[1].y(), 477.0, 0.5);
  EXPECT_NEAR(hil.waypoints_enu[1].x(), -332.5, 0.5);
  const Eigen::Vector2d wp5 = LocalEnu(34.0245, 113.7068).to_east_north(34.0282, 113.7096);
  EXPECT_DOUBLE_EQ(hil.waypoints_enu[4].x(), wp5.x());
  EXPECT_DOUBLE_EQ(hil.waypoints_enu[4].y(), wp5.y());
  // The figures documented in the file.
  EXPECT_NEAR(hil.path.length(), 2913.0, 1.0);
  const CurvatureExtreme extreme = max_abs_curvature(hil.path);
  EXPECT_NEAR(std::abs(extreme.kappa), 0.0183, 0.0001);
  EXPECT_NEAR(extreme.s, 2494.0, 2.0);
  const Feasibility on_hil_box = check_feasibility(hil.path, hil.v_d, InputBox{10.0, 18.0, 0.6});
  EXPECT_TRUE(on_hil_box.feasible) << on_hil_box.message;
  EXPECT_NEAR(on_hil_box.max_turn_rate, 0.274, 0.001);
  const Feasibility on_training_box = check_feasibility(hil.path, 19.0, InputBox{14.0, 24.0, 0.6});
  EXPECT_TRUE(on_training_box.feasible) << on_training_box.message;
  EXPECT_NEAR(on_training_box.max_turn_rate, 0.348, 0.001);
  EXPECT_NO_THROW(validate_for_box(hil, InputBox{10.0, 18.0, 0.6}));
  // The training speed would break Assumption 1 in the HIL box: the reason hil.yaml has v_d = 15.
  EXPECT_THROW(validate_for_box(hil.path, 19.0, InputBox{10.0, 18.0, 0.6}), std::invalid_argument);
}

TEST(PathFile, LoadsTheTrainingPath)
{
  const PathFile training = load_path_file(kDeployPaths + "training.yaml");
  EXPECT_EQ(training.frame, PathFrame::kEnu);
  EXPECT_FALSE(training.path.closed());
  EXPECT_DOUBLE_EQ(training.v_d, 19.0);
  EXPECT_EQ(training.waypoints_enu.size(), 5u);
  EXPECT_DOUBLE_EQ(training.origin_lat_deg, 0.0);
  EXPECT_NEAR(training.path.length(), 3229.0, 1.0);
  const CurvatureExtreme extreme = max_abs_curvature(training.path);
  EXPECT_NEAR(std::abs(extreme.kappa), 0.00428, 0.00001);
  const Feasibility result = check_feasibility(training.path, training.v_d, InputBox{14.0, 24.0, 0.6});
  EXPECT_TRUE(result.feasible) << result.message;
  EXPECT_NEAR(result.max_turn_rate, 0.081, 0.001);
  EXPECT_GT(result.turn_rate_margin, 0.5);
  // Both turn directions appear (the S).
  double most_left = 0.0, most_right = 0.0;
  for (const PathPoint& p : training.path.sample(10.0)) {
    most_left = std::max(most_left, p.kappa);
    most_right = std::min(most_right, p.kappa);
  }
  EXPECT_GT(most_left, 0.004);
  EXPECT_LT(most_right, -0.004);
  // The HIL path turns clearly tighter than the training path (section 5.3 of the paper).
  const PathFile hil = load_path_file(kDeployPaths + "hil.yaml");
  EXPECT_GT(std::abs(max_abs_curvature(hil.path).kappa), 3.0 * std::abs(extreme.kappa));
}

TEST(PathFile, OptionalKeysAndOrigin)
{
  const PathFile file = parse_path_file(
      "name: square\ndescription: a test\nframe: wgs84\norigin: [34.0, 113.0]\nclosed: true\nv_d: 15\n"
      "waypoints: [[34.001, 113.001], [34.001, 113.003], [34.003, 113.003], [34.003, 113.001]]\n",
      "inline");
  EXPECT_EQ(file.name, "square");
  EXPECT_EQ(file.description, "a test");
  EXPECT_DOUBLE_EQ(file.origin_lat_deg, 34.0);
  EXPECT_GT(file.waypoints_enu[0].x(), 90.0);  // 0.001 deg east of the origin ~ 92 m
  EXPECT_GT(file.waypoints_enu[0].y(), 110.0);
  EXPECT_EQ(file.source, "inline");
  EXPECT_EQ(file.v_d_line, 6);
  EXPECT_EQ(file.waypoints_line, 7);
  EXPECT_NO_THROW(parse_path_file(kValidOpen, "x"));
}

TEST(PathFileErrors, MissingFile)
{
  const std::string file = kBadPaths + "does_not_exist.yaml";
  expect_input_error([&] { load_path_file(file); }, file, "", 0, "cannot open path file");
}

TEST(PathFileErrors, MalformedYaml)
{
  const std::string file = kBadPaths + "malformed.yaml";
  try {
    load_path_file(file);
    FAIL() << "malformed YAML accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_GE(e.line(), 5) << e.what();  // the unclosed list starts on line 5
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
  }
  expect_text_error("frame: enu\nv_d: [1, 2\n", "", 3, "malformed YAML");
}

TEST(PathFileErrors, NotAMap)
{
  expect_text_error("- 1\n- 2\n", "", 1, "expected a map");
  expect_text_error("", "", 1, "expected a map");
  expect_text_error("just text\n", "", 1, "expected a map");
}

TEST(PathFileErrors, UnknownAndRepeatedKeys)
{
  expect_text_error(std::string(kValidOpen) + "speed: 19\n", "speed", 5, "unknown key");
  expect_text_error(std::string("v_d: 12\n") + kValidOpen, "v_d", 4, "repeated key (first on line 1)");
}

TEST(PathFileErrors, MissingRequiredKeys)
{
  expect_text_error("frame: enu\nclosed: false\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n", "v_d", 1,
                    "missing required key");
  expect_text_error("closed: false\nv_d: 19\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n", "frame", 1,
                    "missing required key");
  expect_text_error("frame: enu\nv_d: 19\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n", "closed", 1,
                    "missing required key");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\n", "waypoints", 1, "missing required key");
}

TEST(PathFileErrors, WrongTypes)
{
  expect_text_error("frame: enu\nclosed: false\nv_d: fast\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n",
                    "v_d", 3, "expected a number, got 'fast'");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19 m/s\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n",
                    "v_d", 3, "expected a number");
  expect_text_error("frame: enu\nclosed: maybe\nv_d: 19\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n",
                    "closed", 2, "expected true or false");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints: 5\n", "waypoints", 4, "expected a list");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints:\n  - [0, 0]\n  - 7\n  - [1, 2]\n  - [3, 4]\n",
                    "waypoints[1]", 6, "expected [x, y] in metres");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints:\n  - [0, 0]\n  - [1, 2, 3]\n", "waypoints[1]", 6,
                    "of 3 values");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints:\n  - [0, 0]\n  - [1, north]\n", "waypoints[1]", 6,
                    "expected a number, got 'north'");
  expect_text_error(std::string("name: [a, b]\n") + kValidOpen, "name", 1, "expected a string");
  expect_text_error("frame: {a: 1}\nclosed: false\nv_d: 19\nwaypoints: []\n", "frame", 1, "expected a string");
}

TEST(PathFileErrors, BadFrame)
{
  const std::string file = kBadPaths + "bad_frame.yaml";
  expect_input_error([&] { load_path_file(file); }, file, "frame", 2, "unknown frame 'utm' (expected enu or wgs84)");
}

TEST(PathFileErrors, NonFiniteAndOutOfRange)
{
  expect_text_error("frame: enu\nclosed: false\nv_d: .nan\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n",
                    "v_d", 3, "must be finite");
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints:\n  - [0, 0]\n  - [.inf, 50]\n  - [200, 0]\n",
                    "waypoints[1]", 6, "must be finite");
  expect_text_error("frame: enu\nclosed: false\nv_d: -3\nwaypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]\n",
                    "v_d", 3, "must be > 0");
  expect_text_error("frame: wgs84\nclosed: false\nv_d: 15\nwaypoints:\n  - [34, 113]\n  - [95, 113]\n",
                    "waypoints[1]", 6, "latitude");
  expect_text_error("frame: wgs84\nclosed: false\nv_d: 15\nwaypoints:\n  - [34, 113]\n  - [34, 190]\n",
                    "waypoints[1]", 6, "longitude");
  expect_text_error(std::string("origin: [34, 113]\n") + kValidOpen, "origin", 1, "only a wgs84 path has an origin");
}

TEST(PathFileErrors, TooFewPoints)
{
  expect_text_error("frame: enu\nclosed: false\nv_d: 19\nwaypoints:\n  - [0, 0]\n  - [100, 50]\n  - [200, 0]\n",
                    "waypoints", 4, "an open path needs at least 4 waypoints");
  expect_text_error("frame: enu\nclosed: true\nv_d: 19\nwaypoints: [[0, 0], [100, 50], [0, 0]]\n", "waypoints", 4,
                    "a closed path needs at least 3 distinct waypoints, got 2");
}

TEST(PathFileErrors, RepeatedPoints)
{
  const std::string file = kBadPaths + "repeated_waypoint.yaml";
  expect_input_error([&] { load_path_file(file); }, file, "waypoints[2]", 8, "repeats waypoints[1] (line 7)");
  // The same lat/lon twice in a wgs84 file.
  expect_text_error(
      "frame: wgs84\nclosed: true\nv_d: 15\nwaypoints:\n  - [34.0, 113.0]\n  - [34.001, 113.0]\n"
      "  - [34.001, 113.0]\n  - [34.0, 113.001]\n",
      "waypoints[2]", 7, "repeats waypoints[1]");
}

TEST(PathFileErrors, DegenerateGeometryIsNamedOnTheWaypoints)
{
  expect_text_error("frame: enu\nclosed: true\nv_d: 19\nwaypoints: [[0, 0], [10, 0], [20, 0]]\n", "waypoints", 4,
                    "tangent vanishes");
}

TEST(PathFileErrors, ValidateForBoxNamesTheArcLength)
{
  const std::string file = kBadPaths + "infeasible.yaml";
  const PathFile loaded = load_path_file(file);  // loads: only the box makes it infeasible
  const CurvatureExtreme extreme = max_abs_curvature(loaded.path);
  char where[64];
  std::snprintf(where, sizeof where, "path infeasible at s = %.1f m: |v_d kappa| = ", extreme.s);
  expect_input_error([&] { validate_for_box(loaded, InputBox{14.0, 24.0, 0.6}); }, file, "waypoints", 5, where);
  try {
    validate_for_box(loaded.path, loaded.v_d, InputBox{14.0, 24.0, 0.6});
    FAIL() << "infeasible path accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exceeds w_max = 0.6 rad/s"), std::string::npos) << e.what();
  }
  // A speed outside the box names v_d and its line.
  const std::string training = kDeployPaths + "training.yaml";
  const PathFile fast = load_path_file(training);
  expect_input_error([&] { validate_for_box(fast, InputBox{10.0, 18.0, 0.6}); }, training, "v_d", fast.v_d_line,
                     "v_d = 19 m/s is not below v_max = 18 m/s");
  EXPECT_THROW(validate_for_box(fast, InputBox{18.0, 10.0, 0.6}), std::invalid_argument);
}

TEST(PathFileErrors, MangledFilesGiveInputErrorsOnly)
{
  // Random single-character edits of a valid file: each either loads or throws InputError, never
  // anything else (no crash, no stray exception type).
  std::string valid;
  {
    std::ifstream in(kDeployPaths + "hil.yaml");
    std::ostringstream text;
    text << in.rdbuf();
    valid = text.str();
  }
  ASSERT_FALSE(valid.empty());
  std::mt19937 rng(11);
  const std::string alphabet = "[]{}:,-#.0123456789 \nabcxyz'\"&*!|>";
  int errors = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = valid;
    const size_t at = std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng);
    switch (trial % 3) {
      case 0: text.erase(at, 1); break;
      case 1: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      default: text[at] = alphabet[rng() % alphabet.size()]; break;
    }
    try {
      parse_path_file(text, "mangled.yaml");
    } catch (const InputError& e) {
      ++errors;
      EXPECT_EQ(e.file(), "mangled.yaml");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n--- input ---\n" << text;
    }
  }
  EXPECT_GT(errors, 20);  // the edits do break files
}
