#include "path/path_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "path/feasibility.hpp"
#include "path/geodesy.hpp"

namespace curvetrack::path {
namespace {

const char* const kKnownKeys[] = {"name", "description", "frame", "origin", "closed", "v_d", "waypoints"};

int line_of(const YAML::Node& node, int fallback = 0)
{
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

std::string node_kind(const YAML::Node& node)
{
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, int line, const std::string& what) const
  {
    throw InputError(source_, key, line, what);
  }

  double number(const YAML::Node& node, const std::string& key) const
  {
    if (!node.IsScalar()) fail(key, line_of(node), "expected a number, got " + node_kind(node));
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, line_of(node), "expected a number, got " + node_kind(node));
    }
    if (!std::isfinite(value)) fail(key, line_of(node), "must be finite, got " + node.Scalar());
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& key) const
  {
    if (!node.IsScalar()) fail(key, line_of(node), "expected a string, got " + node_kind(node));
    return node.Scalar();
  }

  bool boolean(const YAML::Node& node, const std::string& key) const
  {
    bool value = false;
    if (!node.IsScalar()) fail(key, line_of(node), "expected true or false, got " + node_kind(node));
    try {
      value = node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, line_of(node), "expected true or false, got " + node_kind(node));
    }
    return value;
  }

  // [a, b] with two finite numbers.
  Eigen::Vector2d pair(const YAML::Node& node, const std::string& key, const char* what) const
  {
    if (!node.IsSequence() || node.size() != 2) {
      fail(key, line_of(node), std::string("expected ") + what + ", got " + node_kind(node) +
                                   (node.IsSequence() ? " of " + std::to_string(node.size()) + " values" : ""));
    }
    return {number(node[0], key), number(node[1], key)};
  }

  void check_lat_lon(const Eigen::Vector2d& lat_lon, const std::string& key, int line) const
  {
    if (std::abs(lat_lon[0]) > 90.0) fail(key, line, "latitude " + std::to_string(lat_lon[0]) + " deg is outside [-90, 90]");
    if (std::abs(lat_lon[1]) > 180.0) fail(key, line, "longitude " + std::to_string(lat_lon[1]) + " deg is outside [-180, 180]");
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

}  // namespace

PathFile parse_path_file(const std::string& yaml_text, const std::string& source)
{
  const Reader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    reader.fail("", e.mark.is_null() ? 0 : e.mark.line + 1, "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    reader.fail("", 0, std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) {
    reader.fail("", line_of(root, 1), "expected a map of keys (frame, closed, v_d, waypoints), got " + node_kind(root));
  }
  const int root_line = line_of(root, 1);

  // Collect the keys: unknown and repeated ones are errors (yaml-cpp keeps only one of a repeat).
  std::map<std::string, YAML::Node> values;
  std::map<std::string, int> key_lines;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key_node = it->first;  // a copy: it-> is a temporary proxy
    if (!key_node.IsScalar()) reader.fail("", line_of(key_node, root_line), "keys must be plain names");
    const std::string key = key_node.Scalar();
    bool known = false;
    for (const char* k : kKnownKeys) known = known || key == k;
    if (!known) {
      reader.fail(key, line_of(key_node, root_line),
                  "unknown key (expected name, description, frame, origin, closed, v_d, waypoints)");
    }
    if (values.count(key)) {
      reader.fail(key, line_of(key_node, root_line),
                  "repeated key (first on line " + std::to_string(key_lines[key]) + ")");
    }
    values[key] = it->second;
    key_lines[key] = line_of(key_node, root_line);
  }
  auto required = [&](const std::string& key) -> const YAML::Node& {
    auto it = values.find(key);
    if (it == values.end()) reader.fail(key, root_line, "missing required key");
    return it->second;
  };

  std::string name, description;
  if (values.count("name")) name = reader.text(values["name"], "name");
  if (values.count("description")) description = reader.text(values["description"], "description");

  const std::string frame_text = reader.text(required("frame"), "frame");
  PathFrame frame;
  if (frame_text == "enu") {
    frame = PathFrame::kEnu;
  } else if (frame_text == "wgs84") {
    frame = PathFrame::kWgs84;
  } else {
    reader.fail("frame", line_of(values["frame"]), "unknown frame '" + frame_text + "' (expected enu or wgs84)");
  }
  const bool closed = reader.boolean(required("closed"), "closed");
  const YAML::Node& v_d_node = required("v_d");
  const double v_d = reader.number(v_d_node, "v_d");
  if (!(v_d > 0.0)) reader.fail("v_d", line_of(v_d_node), "must be > 0 m/s, got " + v_d_node.Scalar());

  const YAML::Node& waypoints_node = required("waypoints");
  const int waypoints_line = key_lines["waypoints"];  // the key's line: the list may start below it
  if (!waypoints_node.IsSequence()) {
    reader.fail("waypoints", waypoints_line, "expected a list of [x, y] or [lat, lon] pairs, got " + node_kind(waypoints_node));
  }
  const char* pair_name = frame == PathFrame::kEnu ? "[x, y] in metres" : "[lat, lon] in degrees";
  std::vector<Eigen::Vector2d> raw;
  std::vector<int> lines;
  for (size_t i = 0; i < waypoints_node.size(); ++i) {
    const YAML::Node element = waypoints_node[i];
    const std::string key = "waypoints[" + std::to_string(i) + "]";
    raw.push_back(reader.pair(element, key, pair_name));
    lines.push_back(line_of(element, waypoints_line));
    if (frame == PathFrame::kWgs84) reader.check_lat_lon(raw.back(), key, lines.back());
  }

  double origin_lat = 0.0, origin_lon = 0.0;
  if (values.count("origin")) {
    if (frame != PathFrame::kWgs84) {
      reader.fail("origin", line_of(values["origin"]), "only a wgs84 path has an origin (this one is frame: enu)");
    }
    const Eigen::Vector2d origin = reader.pair(values["origin"], "origin", "[lat, lon] in degrees");
    reader.check_lat_lon(origin, "origin", line_of(values["origin"]));
    origin_lat = origin[0];
    origin_lon = origin[1];
  } else if (frame == PathFrame::kWgs84 && !raw.empty()) {
    origin_lat = raw.front()[0];
    origin_lon = raw.front()[1];
  }

  std::vector<Eigen::Vector2d> enu;
  if (frame == PathFrame::kWgs84) {
    const LocalEnu local(origin_lat, origin_lon);
    for (const Eigen::Vector2d& lat_lon : raw) enu.push_back(local.to_east_north(lat_lon[0], lat_lon[1]));
  } else {
    enu = raw;
  }

  // Check here what Path would refuse, to name the line of the offending waypoint.
  auto same = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < Path::kRepeatTolerance; };
  for (size_t i = 0; i + 1 < enu.size(); ++i) {
    if (same(enu[i], enu[i + 1])) {
      reader.fail("waypoints[" + std::to_string(i + 1) + "]", lines[i + 1],
                  "repeats waypoints[" + std::to_string(i) + "] (line " + std::to_string(lines[i]) +
                      "): remove the duplicate");
    }
  }
  const bool closing_repeat = closed && enu.size() >= 2 && same(enu.front(), enu.back());
  const size_t distinct_count = enu.size() - (closing_repeat ? 1 : 0);
  if (!closed && enu.size() < 4) {
    reader.fail("waypoints", waypoints_line,
                "an open path needs at least 4 waypoints (cubic B-spline control points), got " + std::to_string(enu.size()));
  }
  if (closed && distinct_count < 3) {
    reader.fail("waypoints", waypoints_line,
                "a closed path needs at least 3 distinct waypoints, got " + std::to_string(distinct_count));
  }
  try {
    Path path(enu, closed);
    PathFile file{std::move(path), v_d,  frame, origin_lat, origin_lon, enu, name, description, source,
                  line_of(v_d_node), waypoints_line};
    return file;
  } catch (const std::invalid_argument& e) {
    reader.fail("waypoints", waypoints_line, e.what());
  }
}

PathFile load_path_file(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", 0, "cannot open path file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file, "", 0, "cannot read path file");
  return parse_path_file(text.str(), file);
}

void validate_for_box(const Path& path, double v_d, const InputBox& box)
{
  const Feasibility result = check_feasibility(path, v_d, box);
  if (!result.feasible) throw std::invalid_argument(result.message);
}

void validate_for_box(const PathFile& file, const InputBox& box)
{
  const std::string box_error = box.validation_error();
  if (!box_error.empty()) throw std::invalid_argument("invalid input box: " + box_error);
  const Feasibility result = check_feasibility(file.path, file.v_d, box);
  if (result.feasible) return;
  if (result.violation == Feasibility::Violation::kTurnRate) {
    throw InputError(file.source, "waypoints", file.waypoints_line, result.message);
  }
  throw InputError(file.source, "v_d", file.v_d_line, result.message);
}

}  // namespace curvetrack::path
