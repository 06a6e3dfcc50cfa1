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
#include "service/log.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  report::ReportParams params;
  try {
    service::log::init(argv[0]);
    params = report::ReportParams::parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const InputError& e) {
    service::log::error(e.what());
    std::cerr << report::ReportParams::usage();
    return service::kExitBadInput;
  }
  if (params.help) {
    std::cout << report::ReportParams::usage();
    return service::kExitSuccess;
  }

  std::vector<report::RecordedRun> recordings;
  for (const auto& file : params.files) {
    try {
      service::log::info() << "reading " << file << " ...";
      recordings.push_back(report::read_recording(file, params.ns));
    } catch (const mcap::FormatError& e) {
      service::log::error(e.what());
      if (e.kind() == mcap::FormatError::Kind::Truncated)
        service::log::error(
            "a recording cut off (e.g. its recorder was killed) can be rewritten with "
            "`curvetrack-recorder --recover FILE`");
      return service::kExitBadInput;
    } catch (const InputError& e) {
      service::log::error(e.what());
      return service::kExitBadInput;
    }
  }

  try {
    const auto runs = report::make_report_runs(std::move(recordings), params);
    for (const auto& r : runs) {
      auto line = service::log::info();
      line << "  " << r.label << ": ";
      if (r.metrics)
        line << r.recording.data.tracking.size() << " tracking samples, cross-track RMSE "
             << r.metrics->cross_track_rmse << " m";
      else
        line << r.recording.policies.size() << " policy versions (no flight metrics)";
    }
    for (const auto& path : report::write_report(runs, params)) service::log::info() << "wrote " << path;
  } catch (const std::invalid_argument& e) {  // data the metrics cannot use (e.g. times going backwards)
    service::log::error(e.what());
    return service::kExitBadInput;
  } catch (const std::exception& e) {
    service::log::error(e.what());
    return service::kExitFailure;
  }
  return service::kExitSuccess;
}
