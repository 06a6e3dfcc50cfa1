#include "path/path_message.hpp"

#include <utility>
#include <vector>

namespace curvetrack::path {

Path path_from_msg(const curvetrack_msgs::msg::Path& m)
{
  std::vector<Eigen::Vector2d> points;
  points.reserve(m.control_points().size());
  for (const auto& p : m.control_points()) points.emplace_back(p.x(), p.y());
  return Path(std::move(points), m.closed());
}

}  // namespace curvetrack::path
