#include "report/report_params.hpp"

#include <cmath>
#include <cstdlib>

#include "core/input_error.hpp"
#include "names/names.hpp"

namespace curvetrack::report {

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& what)
{
  throw InputError("command line", flag, 0, what);
}

double number(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    bad(flag, "expected a number, got '" + text + "'");
  return v;
}

}  // namespace

std::string ReportParams::usage()
{
  return "usage: curvetrack-report RUN.mcap [RUN2.mcap ...] --out DIR [options]\n"
         "  Metrics (docs/algorithm.md section 9) and figures from curvetrack recordings: writes\n"
         "  DIR/report.md, DIR/metrics.csv and SVG figures.\n"
         "options:\n"
         "  --out DIR                output folder (created if needed)\n"
         "  --label NAME             name of the next recording's run (repeatable, in file order;\n"
         "                           default: the controller of its commands, else the file name)\n"
         "  --ns NS                  vehicle namespace of the topics (default /uav1)\n"
         "  --convergence-window S   steady-state metrics start S seconds into the run (default 20)\n"
         "  --converge-band M        converged when |y_e| < M metres ... (default 2)\n"
         "  --converge-hold S        ... for S seconds (default 5)\n"
         "  --corner-half-width M    'near a curvature change': within M metres of arc length (default 50)\n"
         "  --title TEXT             report title\n"
         "  -h, --help               this text\n"
         "A recording with only a policy history (learning/policy) contributes the weight-history figure.\n"
         "Exit codes: 0 ok, 1 the output could not be written, 2 bad arguments or recordings.\n";
}

ReportParams ReportParams::parse(const std::vector<std::string>& args)
{
  ReportParams p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "-h" || arg == "--help") {
      p.help = true;
      return p;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      p.files.push_back(arg);
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (const auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      inline_value = true;
    }
    static const char* const kFlags[] = {"--out", "--label", "--ns", "--convergence-window", "--converge-band",
                                         "--converge-hold", "--corner-half-width", "--title"};
    bool known = false;
    for (const char* f : kFlags) known = known || arg == f;
    if (!known) bad(arg, "unknown option (see --help)");
    if (!inline_value) {
      if (i + 1 >= args.size()) bad(arg, "needs a value");
      value = args[++i];
    }
    if (arg == "--out") p.out_dir = value;
    else if (arg == "--label") {
      if (value.empty()) bad(arg, "a label must not be empty");
      p.labels.push_back(value);
    } else if (arg == "--ns") {
      try {
        p.ns = names::normalize_namespace(value);
      } catch (const std::invalid_argument& e) {
        bad(arg, e.what());
      }
    } else if (arg == "--convergence-window") p.metrics.convergence_window = number(arg, value);
    else if (arg == "--converge-band") p.metrics.converge_band = number(arg, value);
    else if (arg == "--converge-hold") p.metrics.converge_hold = number(arg, value);
    else if (arg == "--corner-half-width") p.metrics.corner_half_width = number(arg, value);
    else if (arg == "--title") p.title = value;
  }
  if (p.files.empty()) bad("", "no recording given");
  if (p.out_dir.empty()) bad("--out", "the output folder is required");
  if (p.labels.size() > p.files.size())
    bad("--label", std::to_string(p.labels.size()) + " labels for " + std::to_string(p.files.size()) + " recordings");
  try {
    p.metrics.validate();
  } catch (const std::invalid_argument& e) {
    bad("", e.what());
  }
  return p;
}

}  // namespace curvetrack::report
