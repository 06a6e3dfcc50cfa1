// curvetrack-report RUN.mcap [RUN2.mcap ...] --out DIR [--label NAME ...] [--ns NS] ...:
// the metrics of docs/algorithm.md section 9 and the paper's figures from recordings (see --help).
// Exit codes: 0 ok; 1 the output could not be written; 2 bad arguments, an unreadable, truncated
// or corrupt recording (named with its byte offset), or a recording without the topics needed.
#include <iostream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "mcap/format_error.hpp"
#include "report/recording.hpp"
#include "report/report.hpp"
#include "report/report_params.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  constexpr int kBadInput = InputError::kExitCode;
  report::ReportParams params;
  try {
    params = report::ReportParams::parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const InputError& e) {
    std::cerr << "curvetrack-report: " << e.what() << "\n" << report::ReportParams::usage();
    return kBadInput;
  }
  if (params.help) {
    std::cout << report::ReportParams::usage();
    return 0;
  }

  std::vector<report::RecordedRun> recordings;
  for (const auto& file : params.files) {
    try {
      std::cout << "reading " << file << " ..." << std::endl;
      recordings.push_back(report::read_recording(file, params.ns));
    } catch (const mcap::FormatError& e) {
      std::cerr << "curvetrack-report: " << e.what() << "\n";
      if (e.kind() == mcap::FormatError::Kind::Truncated)
        std::cerr << "curvetrack-report: a recording cut off (e.g. its recorder was killed) can be rewritten with "
                     "`curvetrack-recorder --recover FILE`\n";
      return kBadInput;
    } catch (const InputError& e) {
      std::cerr << "curvetrack-report: " << e.what() << "\n";
      return kBadInput;
    }
  }

  try {
    const auto runs = report::make_report_runs(std::move(recordings), params);
    for (const auto& r : runs) {
      std::cout << "  " << r.label << ": ";
      if (r.metrics)
        std::cout << r.recording.data.tracking.size() << " tracking samples, cross-track RMSE "
                  << r.metrics->cross_track_rmse << " m\n";
      else
        std::cout << r.recording.policies.size() << " policy versions (no flight metrics)\n";
    }
    for (const auto& path : report::write_report(runs, params)) std::cout << "wrote " << path << "\n";
  } catch (const std::invalid_argument& e) {  // data the metrics cannot use (e.g. times going backwards)
    std::cerr << "curvetrack-report: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "curvetrack-report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
