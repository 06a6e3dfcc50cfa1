// The command line of curvetrack-report:
//
//   curvetrack-report RUN.mcap [RUN2.mcap ...] --out DIR [--label NAME ...] [--ns /uav1]
//                     [--convergence-window S] [--converge-band M] [--converge-hold S]
//                     [--corner-half-width M] [--title TEXT]
//
// The i-th --label names the i-th recording; recordings without one are named by their
// controller (ControlCommand.controller), else by their file name.
#pragma once

#include <string>
#include <vector>

#include "metrics/run_metrics.hpp"

namespace curvetrack::report {

struct ReportParams {
  std::vector<std::string> files;
  std::vector<std::string> labels;
  std::string out_dir;
  std::string ns = "/uav1";
  std::string title = "curvetrack run report";
  metrics::MetricsParams metrics;
  bool help = false;

  // Throws curvetrack::InputError (file "command line", key = the flag) for bad arguments. With
  // --help, returns at once with help = true.
  static ReportParams parse(const std::vector<std::string>& args);
  static std::string usage();
};

}  // namespace curvetrack::report
