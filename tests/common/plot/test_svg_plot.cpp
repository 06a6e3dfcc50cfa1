// The SVG plot writer: tick choice, point reduction, and well-formed documents with one polyline
// point per data point.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "plot/svg_plot.hpp"
#include "xml_check.hpp"

namespace curvetrack::plot {
namespace {

TEST(NiceTicks, UseOneTwoFiveSteps)
{
  EXPECT_EQ(nice_ticks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = nice_ticks(-0.37, 1.2, 8);
  ASSERT_GE(t.size(), 3u);
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_NEAR(t.front(), -0.2, 1e-12);
  EXPECT_NEAR(t.back(), 1.2, 1e-12);
  EXPECT_TRUE(nice_ticks(1.0, 1.0).empty());
  EXPECT_TRUE(nice_ticks(0.0, NAN).empty());
}

TEST(NiceTicks, LabelsCarryTheDecimalsTheStepNeeds)
{
  EXPECT_EQ(format_tick(0.5, 0.1), "0.5");
  EXPECT_EQ(format_tick(100.0, 50.0), "100");
  EXPECT_EQ(format_tick(-0.25, 0.05), "-0.25");
  EXPECT_EQ(format_tick(0.0, 0.001), "0.000");
}

TEST(ReducePoints, KeepsEndsAndPeaksWithinTheBudget)
{
  std::vector<double> y(10000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(static_cast<double>(i) * 0.01);
  y[7777] = 50.0;   // a spike must survive
  y[1234] = -60.0;
  const auto kept = reduce_points(y, 400);
  EXPECT_LE(kept.size(), 400u);
  EXPECT_GE(kept.size(), 200u);  // 100 buckets, at least their first and last point
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), y.size() - 1);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 7777u), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), 1234u), kept.end());
  for (std::size_t i = 1; i < kept.size(); ++i) EXPECT_LT(kept[i - 1], kept[i]);
  EXPECT_EQ(reduce_points(std::vector<double>(50, 1.0), 400).size(), 50u);
}

Series series(const std::string& label, std::vector<double> x, std::vector<double> y)
{
  Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

Figure two_panel_figure()
{
  Figure f;
  f.title = "Errors & <limits>";
  Axes& a = f.panels.emplace_back();
  a.x_label = "t [s]";
  a.y_label = "y_e [m]";
  Series s = series("run \"a\"", {}, {});
  for (int i = 0; i < 37; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(std::exp(-i * 0.1));
  }
  a.series.push_back(s);
  Axes& b = f.panels.emplace_back();
  Series limit = series("box", {0.0, 3.6}, {1.0, 1.0});
  limit.dashed = true;
  limit.color = "#555";
  b.series.push_back(limit);
  Series gap = series("", {0, 1, 2, 3, 4}, {0, 1, NAN, 3, 4});
  b.series.push_back(gap);
  return f;
}

TEST(RenderSvg, IsWellFormedWithOnePolylinePointPerDataPoint)
{
  const std::string svg = render_svg(two_panel_figure());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(test::xml_problem(svg), "") << svg.substr(0, 400);
  const auto lines = test::polyline_points(svg);
  // 37 points; the dashed box line; the series with a NaN split in two (2 + 2 points).
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(test::point_count(lines[0]), 37u);
  EXPECT_EQ(test::point_count(lines[1]), 2u);
  EXPECT_EQ(test::point_count(lines[2]), 2u);
  EXPECT_EQ(test::point_count(lines[3]), 2u);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find("Errors &amp; &lt;limits&gt;"), std::string::npos);
  EXPECT_NE(svg.find("run &quot;a&quot;"), std::string::npos);
  EXPECT_NE(svg.find(">y_e [m]<"), std::string::npos);
  EXPECT_EQ(render_svg(two_panel_figure()), svg);  // deterministic
}

TEST(RenderSvg, PointsMapIntoThePlotAreaAndEqualAspectKeepsScale)
{
  Figure f;
  f.width = 600;
  f.panel_height = 400;
  Axes& a = f.panels.emplace_back();
  a.equal_aspect = true;
  a.series.push_back(series("", {0, 100, 100, 0, 0}, {0, 0, 10, 10, 0}));
  const auto lines = test::polyline_points(render_svg(f));
  ASSERT_EQ(lines.size(), 1u);
  std::istringstream in(lines[0]);
  std::vector<std::pair<double, double>> p;
  std::string token;
  while (in >> token) {
    const auto comma = token.find(',');
    p.emplace_back(std::stod(token.substr(0, comma)), std::stod(token.substr(comma + 1)));
  }
  ASSERT_EQ(p.size(), 5u);
  const double dx = p[1].first - p[0].first;    // 100 units wide
  const double dy = p[1].second - p[2].second;  // 10 units high (SVG y grows down)
  EXPECT_GT(dx, 0.0);
  EXPECT_NEAR(dx / dy, 10.0, 0.05);
  for (const auto& [x, y] : p) {
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 600.0);
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, 400.0);
  }
}

TEST(RenderSvg, IntegerAxesTickOnWholeNumbersOnly)
{
  Figure f;
  Axes& a = f.panels.emplace_back();
  a.integer_x = true;
  a.series.push_back(series("w1", {0, 1, 2}, {10, 20, 30}));
  const std::string svg = render_svg(f);
  EXPECT_NE(svg.find(">2</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1.5</text>"), std::string::npos);
  a.integer_x = false;
  EXPECT_NE(render_svg(f).find(">1.5</text>"), std::string::npos);  // the same axis, not integer
}

TEST(RenderSvg, RejectsMismatchedSeries)
{
  Figure f;
  EXPECT_THROW(render_svg(f), std::invalid_argument);  // no panel
  f.panels.emplace_back().series.push_back(series("bad", {1, 2, 3}, {1, 2}));
  EXPECT_THROW(render_svg(f), std::invalid_argument);
}

TEST(WriteSvg, NamesTheFileItCannotCreate)
{
  try {
    write_svg(two_panel_figure(), "/nonexistent-dir/x.svg");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.svg"), std::string::npos);
  }
}

}  // namespace
}  // namespace curvetrack::plot
