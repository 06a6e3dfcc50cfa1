#include "report/report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace curvetrack::report {

namespace {

const char* const kRunColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
constexpr const char* kPathColor = "#a0a0a0";
constexpr const char* kLimitColor = "#555555";

// For the markdown table: "—" for not available, fixed decimals otherwise.
std::string cell(double v, int decimals = 3)
{
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::abs(v) >= 1000.0 ? 0 : decimals, v);
  return buf;
}

// For the CSV: empty for not available, full precision otherwise.
std::string csv_number(double v)
{
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string csv_text(const std::string& text)
{
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string md_text(const std::string& text)
{
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

bool has_flight(const ReportRun& r) { return r.recording.has_flight && r.metrics.has_value(); }

plot::Series line(const std::string& label, std::vector<double> x, std::vector<double> y, const std::string& color,
                  double width = 1.5)
{
  plot::Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = color;
  s.width = width;
  return s;
}

plot::Series limit(const std::string& label, double x0, double x1, double y)
{
  plot::Series s = line(label, {x0, x1}, {y, y}, kLimitColor, 1.2);
  s.dashed = true;
  return s;
}

// A line through (t, y), broken (a NaN point) wherever a gap of the time series lies: a figure
// must not draw a straight line across samples that were never recorded.
plot::Series broken_line(const std::string& label, const std::vector<double>& t, const std::vector<double>& x,
                         const std::vector<double>& y, const std::string& color)
{
  const TopicGaps g = metrics::find_gaps(t);
  std::vector<double> bx, by;
  bx.reserve(x.size() + g.gaps);
  by.reserve(y.size() + g.gaps);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i > 0 && metrics::is_gap(g, t[i] - t[i - 1])) {
      bx.push_back(NAN);
      by.push_back(NAN);
    }
    bx.push_back(x[i]);
    by.push_back(y[i]);
  }
  return line(label, std::move(bx), std::move(by), color);
}

double run_end_time(const std::vector<ReportRun>& runs)
{
  double end = 0.0;
  for (const auto& r : runs)
    if (has_flight(r)) {
      if (!r.recording.data.tracking.empty()) end = std::max(end, r.recording.data.tracking.back().t);
      if (!r.recording.commands.empty()) end = std::max(end, r.recording.commands.back().t);
    }
  return end;
}

}  // namespace

std::string file_safe(const std::string& label)
{
  std::string out;
  for (char c : label) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "run" : out;
}

std::vector<std::string> run_labels(const std::vector<RecordedRun>& runs, const std::vector<std::string>& labels)
{
  std::vector<std::string> out;
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::string name = i < labels.size() ? labels[i] : runs[i].controller;
    if (name.empty()) name = std::filesystem::path(runs[i].file).stem().string();
    const int n = ++seen[name];
    out.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return out;
}

std::string path_from_report(const std::string& path, const std::string& out_dir)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path from = fs::absolute(out_dir.empty() ? fs::path(".") : fs::path(out_dir), ec).lexically_normal();
  const fs::path to = fs::absolute(path, ec).lexically_normal();
  const fs::path relative = ec ? fs::path() : to.lexically_relative(from);
  return relative.empty() ? path : relative.generic_string();
}

std::vector<ReportRun> make_report_runs(std::vector<RecordedRun> recordings, const ReportParams& params)
{
  const auto labels = run_labels(recordings, params.labels);
  std::vector<ReportRun> runs;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    ReportRun r;
    r.label = labels[i];
    r.color = kRunColors[i % (sizeof kRunColors / sizeof kRunColors[0])];
    r.recording = std::move(recordings[i]);
    r.file = path_from_report(r.recording.file, params.out_dir);
    if (r.recording.has_flight) r.metrics = metrics::compute_run_metrics(r.recording.data, params.metrics);
    runs.push_back(std::move(r));
  }
  return runs;
}

namespace {
// The gaps of a topic of the run ("" when the topic is not in the recording).
std::string gap_count(const ReportRun& r, const std::string& relative)
{
  const auto found = r.recording.gaps.find(topic_in(r.recording.ns, relative));
  return found == r.recording.gaps.end() ? std::string() : std::to_string(found->second.gaps);
}
}  // namespace

std::string metrics_csv(const std::vector<ReportRun>& runs)
{
  std::ostringstream out;
  out << "label,file,controller,episode,duration_s,tracking_samples,cross_track_rmse_m,cross_track_rmse_all_m,"
         "heading_rmse_rad,heading_rmse_all_rad,along_track_rmse_m,along_track_rmse_all_m,"
         "max_abs_cross_track_near_curvature_changes_m,curvature_change_points,cost_J,control_effort,"
         "control_effort_v,control_effort_w,commands,commands_outside_box,sim_clipped_commands,convergence_time_s,"
         "min_z_m,altitude_rmse_m,crashed,crash_time_s,tracking_gaps,command_gaps,truth_gaps\n";
  for (const auto& r : runs) {
    if (!has_flight(r)) continue;
    const auto& m = *r.metrics;
    out << csv_text(r.label) << ',' << csv_text(r.file) << ',' << csv_text(r.recording.controller) << ','
        << r.recording.episode << ',' << csv_number(m.duration) << ',' << m.tracking_samples << ','
        << csv_number(m.cross_track_rmse) << ',' << csv_number(m.cross_track_rmse_all) << ','
        << csv_number(m.heading_rmse) << ',' << csv_number(m.heading_rmse_all) << ',' << csv_number(m.along_track_rmse)
        << ',' << csv_number(m.along_track_rmse_all) << ',' << csv_number(m.max_cross_track_near_curvature_changes)
        << ',' << m.curvature_change_points << ',' << csv_number(m.cost) << ',' << csv_number(m.control_effort) << ','
        << csv_number(m.control_effort_v) << ',' << csv_number(m.control_effort_w) << ',' << m.commands << ','
        << m.commands_outside_box << ','
        << (m.sim_clipped_commands ? std::to_string(*m.sim_clipped_commands) : std::string()) << ','
        << csv_number(m.convergence_time) << ',' << csv_number(m.min_altitude) << ',' << csv_number(m.altitude_rmse)
        << ',' << (m.crash_time ? "true" : "false") << ',' << (m.crash_time ? csv_number(*m.crash_time) : std::string())
        << ',' << gap_count(r, "control/tracking") << ',' << gap_count(r, "control/command") << ','
        << gap_count(r, "sim/truth") << '\n';
  }
  return out.str();
}

std::optional<plot::Figure> trajectory_figure(const std::vector<ReportRun>& runs)
{
  plot::Figure f;
  f.title = "Trajectories over the path";
  f.panel_height = 560;
  plot::Axes& ax = f.panels.emplace_back();
  ax.x_label = "east x [m]";
  ax.y_label = "north y [m]";
  ax.equal_aspect = true;
  std::set<std::pair<std::uint32_t, double>> drawn;  // each distinct path once
  for (const auto& r : runs) {
    if (!has_flight(r) || !r.recording.path) continue;
    const auto& p = *r.recording.path;
    if (p.x.empty() || !drawn.insert({p.path_id, p.length}).second) continue;
    std::vector<double> x = p.x, y = p.y;
    if (p.closed) {
      x.push_back(x.front());
      y.push_back(y.front());
    }
    ax.series.push_back(line(drawn.size() == 1 ? "path" : "path " + std::to_string(p.path_id), x, y, kPathColor, 3.0));
  }
  for (const auto& r : runs) {
    if (!has_flight(r) || r.recording.trajectory.empty()) continue;
    std::vector<double> x, y;
    for (const auto& p : r.recording.trajectory) {
      x.push_back(p[0]);
      y.push_back(p[1]);
    }
    ax.series.push_back(broken_line(r.label, r.recording.trajectory_t, x, y, r.color));
  }
  if (ax.series.empty()) return std::nullopt;
  return f;
}

std::optional<plot::Figure> tracking_error_figure(const std::vector<ReportRun>& runs, const metrics::MetricsParams& params)
{
  plot::Figure f;
  f.title = "Tracking errors";
  plot::Axes cross, heading;
  cross.y_label = "cross-track y_e [m]";
  cross.x_label = "t [s]";
  heading.y_label = "heading error psi_e [rad]";
  heading.x_label = "t [s]";
  for (const auto& r : runs) {
    if (!has_flight(r)) continue;
    std::vector<double> t, y, psi;
    for (const auto& k : r.recording.data.tracking) {
      t.push_back(k.t);
      y.push_back(k.y_e);
      psi.push_back(k.psi_e);
    }
    cross.series.push_back(broken_line(r.label, t, t, y, r.color));
    heading.series.push_back(broken_line(r.label, t, t, psi, r.color));
  }
  if (cross.series.empty()) return std::nullopt;
  const double end = run_end_time(runs);
  char band[64];
  std::snprintf(band, sizeof band, "|y_e| = %g m", params.converge_band);
  cross.series.push_back(limit(band, 0.0, end, params.converge_band));
  cross.series.push_back(limit("", 0.0, end, -params.converge_band));
  f.panels.push_back(std::move(cross));
  f.panels.push_back(std::move(heading));
  return f;
}

std::optional<plot::Figure> control_input_figure(const std::vector<ReportRun>& runs)
{
  plot::Figure f;
  f.title = "Control inputs and the input box";
  plot::Axes speed, rate;
  speed.y_label = "airspeed u_v [m/s]";
  speed.x_label = "t [s]";
  rate.y_label = "heading rate u_w [rad/s]";
  rate.x_label = "t [s]";
  std::set<std::tuple<double, double, double>> boxes;
  for (const auto& r : runs) {
    if (!has_flight(r) || r.recording.commands.empty()) continue;
    std::vector<double> t, v, w;
    for (const auto& c : r.recording.commands) {
      t.push_back(c.t);
      v.push_back(c.u_v);
      w.push_back(c.u_w);
    }
    speed.series.push_back(broken_line(r.label, t, t, v, r.color));
    rate.series.push_back(broken_line(r.label, t, t, w, r.color));
    boxes.insert({r.recording.data.box.v_min, r.recording.data.box.v_max, r.recording.data.box.w_max});
  }
  if (speed.series.empty()) return std::nullopt;
  const double end = run_end_time(runs);
  bool first = true;
  for (const auto& [v_min, v_max, w_max] : boxes) {
    speed.series.push_back(limit(first ? "box" : "", 0.0, end, v_min));
    speed.series.push_back(limit("", 0.0, end, v_max));
    rate.series.push_back(limit(first ? "box" : "", 0.0, end, w_max));
    rate.series.push_back(limit("", 0.0, end, -w_max));
    first = false;
  }
  f.panels.push_back(std::move(speed));
  f.panels.push_back(std::move(rate));
  return f;
}

std::optional<plot::Figure> altitude_figure(const std::vector<ReportRun>& runs)
{
  plot::Figure f;
  f.title = "Altitude";
  plot::Axes ax;
  ax.y_label = "altitude z [m]";
  ax.x_label = "t [s]";
  std::set<double> commanded;
  bool crashed = false;
  for (const auto& r : runs) {
    if (!has_flight(r) || r.recording.data.altitude.empty()) continue;
    std::vector<double> t, z;
    for (const auto& a : r.recording.data.altitude) {
      t.push_back(a.t);
      z.push_back(a.z);
      commanded.insert(a.z_command);
    }
    std::string label = r.label;
    if (r.recording.data.crash_time) {
      char at[64];
      std::snprintf(at, sizeof at, " (crashed at t = %.1f s)", *r.recording.data.crash_time);
      label += at;
      crashed = true;
    }
    ax.series.push_back(broken_line(label, t, t, z, r.color));
  }
  if (ax.series.empty()) return std::nullopt;
  const double end = run_end_time(runs);
  bool first = true;
  for (double z : commanded) {
    ax.series.push_back(limit(first ? "commanded altitude" : "", 0.0, end, z));
    first = false;
  }
  if (crashed) ax.series.push_back(limit("ground", 0.0, end, 0.0));
  f.panels.push_back(std::move(ax));
  return f;
}

std::optional<plot::Figure> weight_figure(const ReportRun& run)
{
  const auto& history = run.recording.policies;
  if (history.size() < 2) return std::nullopt;
  // x: the policy-iteration index, unless it does not increase with the version.
  bool by_iteration = true;
  for (std::size_t i = 1; i < history.size(); ++i)
    if (history[i].iteration <= history[i - 1].iteration) by_iteration = false;
  std::size_t size = 0;
  for (const auto& p : history) size = std::max(size, p.weights.size());

  plot::Figure f;
  f.title = "Critic weights, " + run.label;
  plot::Axes weights, change;
  const std::string x_label = by_iteration ? "policy iteration k" : "policy version";
  weights.x_label = x_label;
  weights.integer_x = change.integer_x = true;
  weights.y_label = "weight w_i";
  change.x_label = x_label;
  change.y_label = "log10 ||W(k) - W(k-1)||";
  std::vector<double> x;
  for (const auto& p : history) x.push_back(by_iteration ? p.iteration : p.version);
  for (std::size_t i = 0; i < size; ++i) {
    std::vector<double> y;
    for (const auto& p : history) y.push_back(i < p.weights.size() ? p.weights[i] : NAN);
    weights.series.push_back(line("w" + std::to_string(i + 1), x, y, ""));
  }
  std::vector<double> cx, cy;
  for (std::size_t k = 1; k < history.size(); ++k) {
    const auto& a = history[k - 1].weights;
    const auto& b = history[k].weights;
    if (a.size() != b.size()) continue;  // a basis change: no distance
    double sq = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) sq += (b[i] - a[i]) * (b[i] - a[i]);
    cx.push_back(x[k]);
    cy.push_back(sq > 0.0 ? std::log10(std::sqrt(sq)) : NAN);
  }
  if (x.back() > x.front()) weights.x_range = change.x_range = plot::Range{x.front(), x.back()};  // aligned panels
  f.panels.push_back(std::move(weights));
  if (!cx.empty()) {
    change.series.push_back(line("", cx, cy, run.color));
    f.panels.push_back(std::move(change));
  }
  return f;
}

std::string report_markdown(const std::vector<ReportRun>& runs, const ReportParams& params,
                            const std::vector<FigureFile>& figures)
{
  const auto& mp = params.metrics;
  std::ostringstream md;
  md << "# " << params.title << "\n\n";
  md << "Generated by `curvetrack-report` from " << runs.size() << " recording" << (runs.size() == 1 ? "" : "s")
     << " (namespace `" << params.ns << "`).\n\n";
  md << "## Runs\n\n";
  for (const auto& r : runs) {
    const auto& rec = r.recording;
    md << "- **" << md_text(r.label) << "** — `" << r.file << "`";
    if (rec.has_flight) {
      md << ": controller `" << rec.controller << "`, episode " << rec.episode << ", " << rec.data.tracking.size()
         << " tracking samples, " << rec.commands.size() << " commands";
      if (rec.path)
        md << ", path " << rec.path->path_id << " (" << cell(rec.path->length, 0) << " m, "
           << (rec.path->closed ? "closed" : "open") << "), box " << rec.path->box.v_min << " <= u_v <= "
           << rec.path->box.v_max << " m/s, |u_w| <= " << rec.path->box.w_max << " rad/s";
    } else {
      md << ": learning run, " << rec.policies.size() << " policy versions";
      if (!rec.policy_topic.empty()) md << " on `" << rec.policy_topic << "`";
    }
    md << "\n";
    for (const auto& note : rec.notes) md << "  - " << md_text(note) << "\n";
  }

  md << "\n## Metrics\n\n";
  bool any = false;
  for (const auto& r : runs) any = any || has_flight(r);
  if (!any) {
    md << "No flight recording (tracking, command and path topics): no metrics.\n";
  } else {
    char window[32];
    std::snprintf(window, sizeof window, "%g", mp.convergence_window);
    md << "| run | controller | duration [s] | y_e RMSE, t >= " << window
       << " s [m] | y_e RMSE, all [m] | psi_e RMSE, t >= " << window << " s [rad] | x_e RMSE, t >= " << window
       << " s [m] | max \\|y_e\\| near curvature changes [m] | cost J | control effort | commands outside box | "
          "clipped by sim | time to converge [s] | min z [m] | z RMSE [m] | crashed |\n";
    md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : runs) {
      if (!has_flight(r)) continue;
      const auto& m = *r.metrics;
      md << "| " << md_text(r.label) << " | " << md_text(r.recording.controller) << " | " << cell(m.duration, 1)
         << " | " << cell(m.cross_track_rmse) << " | " << cell(m.cross_track_rmse_all) << " | " << cell(m.heading_rmse)
         << " | " << cell(m.along_track_rmse) << " | " << cell(m.max_cross_track_near_curvature_changes) << " | "
         << cell(m.cost, 1) << " | " << cell(m.control_effort, 1) << " | " << m.commands_outside_box << " / "
         << m.commands << " | " << (m.sim_clipped_commands ? std::to_string(*m.sim_clipped_commands) : "—") << " | "
         << (std::isnan(m.convergence_time) ? std::string("not converged") : cell(m.convergence_time, 2)) << " | "
         << cell(m.min_altitude, 1) << " | " << cell(m.altitude_rmse, 2) << " | "
         << (m.crash_time ? "**yes**, at t = " + cell(*m.crash_time, 1) + " s"
                          : std::string(r.recording.data.altitude.empty() ? "—" : "no"))
         << " |\n";
    }
    md << "\nAll numbers, with more columns (whole-run RMS of every error, effort per input), are in "
          "[metrics.csv](metrics.csv).\n";
  }

  md << "\n### Definitions\n\n"
     << "Times are the messages' header stamps; t = 0 at the run's first tracking sample. Every RMS and integral "
        "weighs samples by the time they cover (trapezoid rule), so dropped samples neither add nor hide error.\n\n"
     << "- **y_e, psi_e, x_e RMSE**: sqrt(integral e^2 dt / T) of the cross-track, heading and along-track errors of "
        "`control/tracking`, over t >= "
     << mp.convergence_window << " s (the convergence window; \"all\": the whole run).\n"
     << "- **max |y_e| near curvature changes**: the largest |y_e| at t >= " << mp.convergence_window
     << " s while the VTP is within " << mp.corner_half_width
     << " m of arc length of a curvature change point of the path: a sign change of kappa, or the peak (the middle of "
        "a flat "
        "peak) of |dkappa/ds| in each stretch where |dkappa/ds| >= "
     << mp.curvature.rate_fraction
     << " x its maximum over the path (entering and leaving each bend), from the path's samples.\n"
     << "- **cost J**: integral of `cost_rate` = E(x_e) + U(u_tilde) (docs/algorithm.md section 5) over the run.\n"
     << "- **control effort**: integral of u_tilde' R u_tilde dt with R = I, i.e. of u_tilde_v^2 + u_tilde_w^2 "
        "(the feedback added to the feed-forward), over the run.\n"
     << "- **commands outside box**: commands with u_v outside [v_min, v_max] or |u_w| > w_max of the path's box "
        "(the boundary is inside), of all the run's commands; **clipped by sim**: the increase of SimTruth's "
        "`clipped_commands` over the run.\n"
     << "- **time to converge**: the first t at which |y_e| < " << mp.converge_band << " m and stays so for "
     << mp.converge_hold << " s.\n"
     << "- **min z**, **z RMSE**: the lowest true altitude of `sim/truth` and the RMS of its difference from the "
        "commanded altitude (SimTruth `altitude_command`) over the run; **crashed**: the sim flagged the vehicle as "
        "on the ground (`floor_altitude`), after which it was no longer flown.\n"
     << "- **gaps**: where a per-step topic (tracking, command, truth) has a stamp difference above 1.5 x its median "
        "one, samples are missing (best-effort topics, realtime runs); truth that starts after the first command or "
        "ends before the last (a recorder that matched the sim late) is a gap too: counted per topic in the runs' "
        "notes and metrics.csv, and the figures' lines break there.\n";

  if (!figures.empty()) {
    md << "\n## Figures\n\n";
    for (const auto& f : figures) md << "![" << f.caption << "](" << f.file << ")\n\n" << "*" << f.caption << "*\n\n";
  }
  return md.str();
}

namespace {

void write_text(const std::filesystem::path& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot create the file");
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": writing failed");
}

}  // namespace

std::vector<std::string> write_report(const std::vector<ReportRun>& runs, const ReportParams& params)
{
  const std::filesystem::path dir(params.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(params.out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));

  std::vector<std::string> written;
  std::vector<FigureFile> figures;
  auto figure = [&](const std::optional<plot::Figure>& f, const std::string& file, const std::string& caption) {
    if (!f) return;
    plot::write_svg(*f, (dir / file).string());
    written.push_back((dir / file).string());
    figures.push_back({file, caption});
  };
  figure(trajectory_figure(runs), "trajectories.svg", "Trajectories over the path (grey), one line per run");
  figure(tracking_error_figure(runs, params.metrics), "tracking_errors.svg",
         "Cross-track error y_e and heading error psi_e against time");
  figure(control_input_figure(runs), "control_inputs.svg",
         "Commanded airspeed u_v and heading rate u_w, with the input box (dashed)");
  figure(altitude_figure(runs), "altitude.svg", "True altitude z against time, with the commanded altitude (dashed)");
  for (const auto& r : runs)
    figure(weight_figure(r), "weights_" + file_safe(r.label) + ".svg",
           "Critic weights against policy iteration and their change per iteration, " + r.label);

  write_text(dir / "metrics.csv", metrics_csv(runs));
  written.push_back((dir / "metrics.csv").string());
  write_text(dir / "report.md", report_markdown(runs, params, figures));
  written.push_back((dir / "report.md").string());
  return written;
}

}  // namespace curvetrack::report
