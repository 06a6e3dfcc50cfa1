// A small SVG plot writer for reports: line series on linear axes with ticks, grid, labels and a
// legend; one or more panels stacked in a figure. No dependencies, deterministic output (same
// input -> same bytes), so generated reports can be committed and diffed.
//
//   plot::Figure fig;
//   fig.title = "Cross-track error";
//   auto& ax = fig.panels.emplace_back();
//   ax.x_label = "t [s]"; ax.y_label = "y_e [m]";
//   ax.series.push_back({"irl", t, y_e});
//   plot::write_svg(fig, "cross_track.svg");
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace curvetrack::plot {

struct Series {
  std::string label;      // legend text; "" keeps the series out of the legend
  std::vector<double> x;  // same size as y; a non-finite x or y breaks the line there
  std::vector<double> y;
  std::string color;      // any SVG colour; "" takes the next colour of the palette
  bool dashed = false;
  double width = 1.5;     // stroke width [px]
};

struct Range {
  double min = 0.0;
  double max = 1.0;
};

struct Axes {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  // One data unit on x is as long as one on y (trajectories over a map): the shorter range grows.
  bool equal_aspect = false;
  // Fixed ranges; by default the bounds of the finite data with a small margin.
  std::optional<Range> x_range;
  std::optional<Range> y_range;
  // x counts something (iterations): ticks on whole numbers only.
  bool integer_x = false;
};

struct Figure {
  std::string title;
  double width = 760.0;         // [px]
  double panel_height = 300.0;  // [px] per panel, the figure's height follows
  std::vector<Axes> panels;     // stacked top to bottom
  // Series longer than this are reduced to at most this many points (keeping each bucket's
  // first, last, lowest and highest point, so peaks survive) to keep the files small.
  std::size_t max_points_per_series = 4000;

  // Throws std::invalid_argument: no panel, a series with x/y of different sizes, bad sizes.
  void validate() const;
};

// "Nice" tick positions (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// A tick label with as many decimals as the tick step needs.
std::string format_tick(double value, double step);

// Indices of the points kept when a series of n points is reduced to at most max_points (all of
// them when n <= max_points), ascending; see Figure::max_points_per_series.
std::vector<std::size_t> reduce_points(const std::vector<double>& y, std::size_t max_points);

// "&", "<", ">", '"' escaped for XML text and attributes.
std::string xml_escape(const std::string& text);

// The figure as a standalone SVG document (starts with "<svg"). Throws std::invalid_argument.
std::string render_svg(const Figure& figure);
// Writes render_svg(figure) to path; throws std::runtime_error naming the file if it cannot.
void write_svg(const Figure& figure, const std::string& path);

}  // namespace curvetrack::plot
