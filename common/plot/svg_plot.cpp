#include "plot/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace curvetrack::plot {

namespace {

// Matplotlib's "tab10": distinct, readable on white, familiar from the paper's style of figure.
const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];

constexpr double kLeftMargin = 72.0;
constexpr double kRightMargin = 18.0;
constexpr double kLegendWidth = 150.0;
constexpr double kTopMargin = 30.0;
constexpr double kBottomMargin = 44.0;
constexpr double kFigureTitleHeight = 28.0;
constexpr double kLegendRowHeight = 17.0;

std::string number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

Range data_range(const Axes& axes, bool x)
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const auto& s : axes.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double v = x ? s.x[i] : s.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {  // a constant: give it some room
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    return {lo - pad, hi + pad};
  }
  return {lo, hi};
}

Range with_margin(Range r, double fraction)
{
  const double pad = (r.max - r.min) * fraction;
  return {r.min - pad, r.max + pad};
}

// Grows the shorter of the two ranges (about its centre) so that units per pixel agree.
void equalise(Range& xr, Range& yr, double width_px, double height_px)
{
  const double x_per_px = (xr.max - xr.min) / width_px;
  const double y_per_px = (yr.max - yr.min) / height_px;
  if (x_per_px > y_per_px) {
    const double half = 0.5 * x_per_px * height_px;
    const double mid = 0.5 * (yr.min + yr.max);
    yr = {mid - half, mid + half};
  } else {
    const double half = 0.5 * y_per_px * width_px;
    const double mid = 0.5 * (xr.min + xr.max);
    xr = {mid - half, mid + half};
  }
}

bool has_legend(const Axes& axes)
{
  return std::any_of(axes.series.begin(), axes.series.end(), [](const Series& s) { return !s.label.empty(); });
}

// legend_space: whether any panel of the figure has a legend (then all reserve its room, so the
// panels' x axes line up).
void render_panel(std::ostringstream& out, const Axes& axes, double top, const Figure& figure, int panel_index,
                  std::size_t& palette_next, bool legend_space)
{
  const double legend = legend_space ? kLegendWidth : 0.0;
  const double left = kLeftMargin;
  const double plot_w = figure.width - kLeftMargin - kRightMargin - legend;
  const double plot_top = top + kTopMargin;
  const double plot_h = figure.panel_height - kTopMargin - kBottomMargin;

  Range xr = axes.x_range ? *axes.x_range : data_range(axes, true);
  Range yr = axes.y_range ? *axes.y_range : with_margin(data_range(axes, false), 0.05);
  if (axes.equal_aspect) {
    if (!axes.x_range) xr = with_margin(xr, 0.03);
    equalise(xr, yr, plot_w, plot_h);
  }
  auto px = [&](double x) { return left + (x - xr.min) / (xr.max - xr.min) * plot_w; };
  auto py = [&](double y) { return plot_top + plot_h - (y - yr.min) / (yr.max - yr.min) * plot_h; };

  const std::string clip_id = "clip" + std::to_string(panel_index);
  out << "<clipPath id=\"" << clip_id << "\"><rect x=\"" << number(left) << "\" y=\"" << number(plot_top)
      << "\" width=\"" << number(plot_w) << "\" height=\"" << number(plot_h) << "\"/></clipPath>\n";
  out << "<g class=\"panel\">\n";
  if (!axes.title.empty())
    out << "<text x=\"" << number(left + plot_w / 2) << "\" y=\"" << number(top + kTopMargin - 10)
        << "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" << xml_escape(axes.title) << "</text>\n";

  // Grid and ticks.
  auto xt = nice_ticks(xr.min, xr.max, std::max(3, static_cast<int>(plot_w / 90)));
  if (axes.integer_x && xt.size() > 1 && xt[1] - xt[0] < 1.0) {  // no ticks between whole numbers
    xt.clear();
    for (double v = std::ceil(xr.min); v <= xr.max; v += 1.0) xt.push_back(v);
  }
  const auto yt = nice_ticks(yr.min, yr.max, std::max(3, static_cast<int>(plot_h / 45)));
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const double y_step = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  out << "<g class=\"grid\" stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
  for (double v : xt)
    out << "<line x1=\"" << number(px(v)) << "\" y1=\"" << number(plot_top) << "\" x2=\"" << number(px(v))
        << "\" y2=\"" << number(plot_top + plot_h) << "\"/>\n";
  for (double v : yt)
    out << "<line x1=\"" << number(left) << "\" y1=\"" << number(py(v)) << "\" x2=\"" << number(left + plot_w)
        << "\" y2=\"" << number(py(v)) << "\"/>\n";
  out << "</g>\n<g class=\"ticks\" font-size=\"11\" fill=\"#333\">\n";
  for (double v : xt)
    out << "<text x=\"" << number(px(v)) << "\" y=\"" << number(plot_top + plot_h + 15)
        << "\" text-anchor=\"middle\">" << format_tick(v, x_step) << "</text>\n";
  for (double v : yt)
    out << "<text x=\"" << number(left - 6) << "\" y=\"" << number(py(v) + 4) << "\" text-anchor=\"end\">"
        << format_tick(v, y_step) << "</text>\n";
  out << "</g>\n";
  out << "<rect x=\"" << number(left) << "\" y=\"" << number(plot_top) << "\" width=\"" << number(plot_w)
      << "\" height=\"" << number(plot_h) << "\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  if (!axes.x_label.empty())
    out << "<text x=\"" << number(left + plot_w / 2) << "\" y=\"" << number(plot_top + plot_h + 34)
        << "\" text-anchor=\"middle\">" << xml_escape(axes.x_label) << "</text>\n";
  if (!axes.y_label.empty()) {
    const double ly = plot_top + plot_h / 2;
    out << "<text x=\"16\" y=\"" << number(ly) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << number(ly)
        << ")\">" << xml_escape(axes.y_label) << "</text>\n";
  }

  // Series, clipped to the plot area; a non-finite point ends one polyline and starts the next.
  std::vector<std::string> colors;
  out << "<g clip-path=\"url(#" << clip_id << ")\" fill=\"none\">\n";
  for (const auto& s : axes.series) {
    const std::string color = s.color.empty() ? kPalette[palette_next++ % kPaletteSize] : s.color;
    colors.push_back(color);
    const auto kept = reduce_points(s.y, figure.max_points_per_series);
    std::vector<std::string> runs;
    std::string current;
    std::size_t current_count = 0;
    auto finish = [&] {
      if (current_count >= 1) runs.push_back(current);
      current.clear();
      current_count = 0;
    };
    for (std::size_t i : kept) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        finish();
        continue;
      }
      if (current_count > 0) current += ' ';
      current += number(px(s.x[i])) + "," + number(py(s.y[i]));
      ++current_count;
    }
    finish();
    for (const auto& points : runs) {
      out << "<polyline stroke=\"" << xml_escape(color) << "\" stroke-width=\"" << number(s.width) << "\"";
      if (s.dashed) out << " stroke-dasharray=\"6 4\"";
      out << " stroke-linejoin=\"round\" points=\"" << points << "\"/>\n";
    }
  }
  out << "</g>\n";

  if (has_legend(axes)) {
    const double lx = left + plot_w + 12;
    double ly = plot_top + 8;
    out << "<g class=\"legend\" font-size=\"11\">\n";
    for (std::size_t i = 0; i < axes.series.size(); ++i) {
      const auto& s = axes.series[i];
      if (s.label.empty()) continue;
      out << "<line x1=\"" << number(lx) << "\" y1=\"" << number(ly) << "\" x2=\"" << number(lx + 22) << "\" y2=\""
          << number(ly) << "\" stroke=\"" << xml_escape(colors[i]) << "\" stroke-width=\"" << number(std::max(2.0, s.width))
          << "\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
      out << "<text x=\"" << number(lx + 28) << "\" y=\"" << number(ly + 4) << "\">" << xml_escape(s.label) << "</text>\n";
      ly += kLegendRowHeight;
    }
    out << "</g>\n";
  }
  out << "</g>\n";
}

}  // namespace

void Figure::validate() const
{
  if (panels.empty()) throw std::invalid_argument("plot: a figure needs at least one panel");
  if (!(width >= 200.0) || !(panel_height >= 100.0))
    throw std::invalid_argument("plot: figure width must be >= 200 px and panel_height >= 100 px");
  if (max_points_per_series < 8) throw std::invalid_argument("plot: max_points_per_series must be >= 8");
  for (const auto& axes : panels) {
    for (const auto& s : axes.series)
      if (s.x.size() != s.y.size())
        throw std::invalid_argument("plot: series '" + s.label + "' has " + std::to_string(s.x.size()) + " x and " +
                                    std::to_string(s.y.size()) + " y values");
    for (const auto* r : {&axes.x_range, &axes.y_range})
      if (*r && !((*r)->max > (*r)->min)) throw std::invalid_argument("plot: a fixed range needs max > min");
  }
}

std::vector<double> nice_ticks(double lo, double hi, int target)
{
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || target < 1) return {};
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    double v = first + i * step;
    if (v > hi + 1e-9 * step) break;
    if (std::abs(v) < 1e-12 * step) v = 0.0;  // no "-0"
    ticks.push_back(v);
  }
  return ticks;
}

std::string format_tick(double value, double step)
{
  char buf[32];
  const double a = std::abs(value);
  if ((a >= 1e6 || (a > 0 && a < 1e-4)) || !(step > 0)) {
    std::snprintf(buf, sizeof buf, "%g", value);
  } else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

std::vector<std::size_t> reduce_points(const std::vector<double>& y, std::size_t max_points)
{
  const std::size_t n = y.size();
  std::vector<std::size_t> kept;
  if (n <= max_points || max_points < 4) {
    kept.resize(n);
    for (std::size_t i = 0; i < n; ++i) kept[i] = i;
    return kept;
  }
  const std::size_t buckets = max_points / 4;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * n / buckets;
    const std::size_t end = (b + 1) * n / buckets;
    if (begin >= end) continue;
    std::size_t lo = begin, hi = begin;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(y[i])) continue;
      if (!std::isfinite(y[lo]) || y[i] < y[lo]) lo = i;
      if (!std::isfinite(y[hi]) || y[i] > y[hi]) hi = i;
    }
    std::size_t picks[4] = {begin, lo, hi, end - 1};
    std::sort(picks, picks + 4);
    for (std::size_t p : picks)
      if (kept.empty() || kept.back() != p) kept.push_back(p);
  }
  return kept;
}

std::string xml_escape(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string render_svg(const Figure& figure)
{
  figure.validate();
  const double title_h = figure.title.empty() ? 0.0 : kFigureTitleHeight;
  const double height = title_h + figure.panel_height * static_cast<double>(figure.panels.size());
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(figure.width) << "\" height=\"" << number(height)
      << "\" viewBox=\"0 0 " << number(figure.width) << " " << number(height)
      << "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!figure.title.empty())
    out << "<text x=\"" << number(figure.width / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\" "
        << "font-weight=\"bold\">" << xml_escape(figure.title) << "</text>\n";
  std::size_t palette_next = 0;
  const bool legend_space = std::any_of(figure.panels.begin(), figure.panels.end(), has_legend);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    // Each panel starts the palette afresh, so one run keeps its colour across panels.
    palette_next = 0;
    render_panel(out, figure.panels[i], title_h + figure.panel_height * static_cast<double>(i), figure,
                 static_cast<int>(i), palette_next, legend_space);
  }
  out << "</svg>\n";
  return out.str();
}

void write_svg(const Figure& figure, const std::string& path)
{
  const std::string text = render_svg(figure);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error(path + ": cannot create the SVG file");
  file << text;
  file.close();
  if (!file) throw std::runtime_error(path + ": writing the SVG file failed");
}

}  // namespace curvetrack::plot
