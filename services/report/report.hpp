// The report of a set of recorded runs: a metrics table (report.md, metrics.csv) and SVG figures —
// trajectories over the path (paper Fig. 5/6), cross-track and heading error against time
// (Fig. 7), control inputs with the input box, altitude against time, and the critic weights against iteration
// (Fig. 2b/4b). Pure functions of the runs, plus write_report() that puts them in a folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "metrics/run_metrics.hpp"
#include "plot/svg_plot.hpp"
#include "report/recording.hpp"
#include "report/report_params.hpp"

namespace curvetrack::report {

struct ReportRun {
  std::string label;
  RecordedRun recording;
  std::optional<metrics::RunMetrics> metrics;  // flight runs only
  std::string color;                           // the run's colour in every figure
  std::string file;  // the recording, relative to the report's folder (no machine path in the report)
};

// path as the report in out_dir names it: relative to out_dir (both made absolute first).
std::string path_from_report(const std::string& path, const std::string& out_dir);

// Names the runs: the i-th label, else the controller, else the file name without extension;
// a repeated name gets "-2", "-3", ...
std::vector<std::string> run_labels(const std::vector<RecordedRun>& runs, const std::vector<std::string>& labels);

// Labels, colours and metrics for each recording.
std::vector<ReportRun> make_report_runs(std::vector<RecordedRun> recordings, const ReportParams& params);

std::string metrics_csv(const std::vector<ReportRun>& runs);

// nullopt when no run has what the figure shows.
std::optional<plot::Figure> trajectory_figure(const std::vector<ReportRun>& runs);
std::optional<plot::Figure> tracking_error_figure(const std::vector<ReportRun>& runs, const metrics::MetricsParams& params);
std::optional<plot::Figure> control_input_figure(const std::vector<ReportRun>& runs);
std::optional<plot::Figure> altitude_figure(const std::vector<ReportRun>& runs);  // needs sim/truth
std::optional<plot::Figure> weight_figure(const ReportRun& run);  // needs >= 2 policy versions

struct FigureFile {
  std::string file;     // name inside the output folder, e.g. "trajectories.svg"
  std::string caption;
};

std::string report_markdown(const std::vector<ReportRun>& runs, const ReportParams& params,
                            const std::vector<FigureFile>& figures);

// Writes report.md, metrics.csv and the figures into params.out_dir (created if needed); returns the
// paths written. Throws std::runtime_error naming the file that could not be written.
std::vector<std::string> write_report(const std::vector<ReportRun>& runs, const ReportParams& params);

// A file-name-safe version of a label ("irl/v2" -> "irl_v2").
std::string file_safe(const std::string& label);

}  // namespace curvetrack::report
