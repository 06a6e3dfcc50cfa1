#include "offline_commands.hpp"

#include "offline/fly_command.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "control/controller_factory.hpp"
#include "core/input_error.hpp"
#include "learning/closed_loop.hpp"
#include "learning/policy_file.hpp"
#include "learning/policy_iteration.hpp"
#include "learning/tracking_evaluation.hpp"
#include "learning/training_config.hpp"
#include "path/path_file.hpp"
#include "service/log.hpp"

namespace curvetrack::offline {

namespace {

const char* const kCsvHeader = "t,x,y,psi,s,x_d,y_d,psi_d,kappa_d,x_e,y_e,psi_e,u_v,u_w,cost";

double parse_double(const std::string& key, const std::string& text)
{
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) throw UsageError("--" + key + ": expected a finite number, got '" + text + "'");
  return v;
}

std::string join(const Eigen::VectorXd& w, int precision = 6)
{
  std::ostringstream s;
  s << std::setprecision(precision) << "[";
  for (Eigen::Index i = 0; i < w.size(); ++i) s << (i ? " " : "") << w[i];
  s << "]";
  return s.str();
}

InputBox box_option(const Options& o, const InputBox& fallback)
{
  if (!o.has("box")) return fallback;
  const std::vector<double> b = o.numbers("box", 3);
  InputBox box{b[0], b[1], b[2]};
  if (const std::string why = box.validation_error(); !why.empty()) throw UsageError("--box: " + why);
  return box;
}

// The controller an episode/evaluate command asked for, plus its cost weights.
struct ChosenController {
  std::unique_ptr<control::Controller> controller;
  control::CostWeights cost;
  std::string description;
  double policy_v_d = 0.0;  // > 0 when a policy file gave one
  std::string box_source;   // where the box came from, for the output
};

ChosenController choose_controller(const Options& o, const std::string& default_kind)
{
  ChosenController c;
  const std::string name = o.text("controller", default_kind);
  control::ControllerKind kind{};
  try {
    kind = control::parse_controller_kind(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--controller: ") + e.what());
  }
  const bool has_policy = o.has("policy"), has_weights = o.has("weights");
  if (kind == control::ControllerKind::kIrl) {
    if (has_policy == has_weights) throw UsageError("--controller irl needs exactly one of --policy FILE or --weights w1,...,wn");
    control::CriticPolicy policy;
    if (has_policy) {
      if (o.has("basis") || o.has("basis-params")) throw UsageError("--basis/--basis-params go with --weights, not --policy");
      const learning::PolicyFile file = learning::load_policy_file(o.text("policy"));
      policy = file.policy;
      c.policy_v_d = file.v_d;
      c.description = "irl (policy " + o.text("policy") + ", basis " + policy.basis->name() + ")";
    } else {
      const std::string basis = o.text("basis", "paper9");
      std::vector<double> params;
      if (o.has("basis-params")) params = o.numbers("basis-params");
      try {
        policy.basis = control::make_basis(basis, params);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--basis: ") + e.what());
      }
      const std::vector<double> w = o.numbers("weights");
      if (static_cast<int>(w.size()) != policy.basis->size())
        throw UsageError("--weights: basis " + basis + " needs " + std::to_string(policy.basis->size()) + " weights, got " + std::to_string(w.size()));
      policy.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
      c.description = "irl (basis " + basis + ", weights " + join(policy.weights) + ")";
    }
    c.box_source = o.has("box") ? "--box" : has_policy ? "the policy file" : "the default, Table 1";
    policy.box = box_option(o, policy.box);
    c.cost = policy.cost;
    c.controller = std::make_unique<control::IrlController>(policy);
  } else {
    if (has_policy || has_weights || o.has("basis") || o.has("basis-params")) throw UsageError("--policy/--weights/--basis only go with --controller irl");
    c.box_source = o.has("box") ? "--box" : "the default, Table 1";
    c.controller = control::make_baseline(kind, box_option(o, InputBox{}));
    c.description = name + " (default gains)";
  }
  return c;
}

// The path file, checked against the v_d flown and the box; an infeasible v_d is blamed on where
// it came from: --vd, the policy file, or the path file's own v_d line.
path::PathFile load_checked_path(const Options& o, const ChosenController& c, double v_d, const InputBox& box)
{
  path::PathFile file = path::load_path_file(o.text("path"));
  try {
    path::validate_for_box(file.path, v_d, box);
  } catch (const std::invalid_argument& e) {
    if (o.has("vd")) throw UsageError("--vd " + o.text("vd") + ": " + e.what());
    if (c.policy_v_d > 0) throw InputError(o.text("policy"), "v_d", 0, e.what());
    throw InputError(o.text("path"), "v_d", file.v_d_line, e.what());
  }
  return file;
}

}  // namespace

Options::Options(const std::vector<std::string>& args, const std::vector<std::string>& known)
{
  const std::set<std::string> allowed(known.begin(), known.end());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || a.size() < 3) throw UsageError("unexpected argument '" + a + "'");
    const std::string key = a.substr(2);
    if (!allowed.count(key)) throw UsageError("unknown option '" + a + "'");
    if (i + 1 >= args.size()) throw UsageError("option '" + a + "' needs a value");
    if (values_.count(key)) throw UsageError("option '" + a + "' given twice");
    values_[key] = args[++i];
  }
}

std::string Options::text(const std::string& key) const
{
  const auto it = values_.find(key);
  if (it == values_.end()) throw UsageError("missing required option --" + key);
  return it->second;
}
std::string Options::text(const std::string& key, const std::string& fallback) const { return has(key) ? text(key) : fallback; }
double Options::number(const std::string& key) const { return parse_double(key, text(key)); }
double Options::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }
long Options::integer(const std::string& key, long fallback) const
{
  if (!has(key)) return fallback;
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 1e15) throw UsageError("--" + key + ": expected an integer, got '" + text(key) + "'");
  return static_cast<long>(v);
}
std::vector<double> Options::numbers(const std::string& key, std::size_t expected_count) const
{
  std::vector<double> out;
  std::stringstream s(text(key));
  for (std::string item; std::getline(s, item, ',');) out.push_back(parse_double(key, item));
  if (out.empty()) throw UsageError("--" + key + ": expected comma-separated numbers");
  if (expected_count && out.size() != expected_count)
    throw UsageError("--" + key + ": expected " + std::to_string(expected_count) + " comma-separated numbers, got " + std::to_string(out.size()));
  return out;
}

std::string usage()
{
  return "usage:\n"
         "  curvetrack-offline episode --path FILE --controller irl|plos|nlgl|bs|npfg\n"
         "        [--weights w1,...,wn [--basis NAME] [--basis-params p1,...] | --policy FILE]\n"
         "        [--e0 XE,YE,PSIE] [--s0 S] [--vd V] [--box VMIN,VMAX,WMAX] [--dt DT] [--duration T] --out run.csv\n"
         "  curvetrack-offline train --config FILE [--out POLICY.yaml]\n"
         "  curvetrack-offline evaluate --path FILE [--controller irl|plos|nlgl|bs|npfg] [--policy FILE | --weights "
         "... "
         "[--basis NAME]]\n"
         "        [--starts N] [--seed S] [--vd V] [--box VMIN,VMAX,WMAX] [--dt DT] [--cost-q Q1,Q2,Q3] [--cost-r "
         "R1,R2]\n"
         "  curvetrack-offline fly --path FILE [--controller KIND] [--policy FILE] [--sim-params FILE] [--sim-set "
         "'k:=v;...']\n"
         "        [--controller-params FILE] [--controller-set 'k:=v;...']\n"
         "        [--box VMIN,VMAX,WMAX] [--vd V] [--wind E,N] [--gusts none|light|moderate] [--seed S] [--duration "
         "T]\n"
         "        [--start OFFSET,HEADING] [--state ekf|perfect] [--model fixed_wing|kinematic] [--csv FILE]\n"
         "        (the services' sim, estimator and controller in one process, lockstep; prints the flight metrics)\n"
         "  curvetrack-offline COMMAND --help      the command's options in full\n"
         "  (--weights without --basis means paper9; --vd defaults to the policy's, else the path file's v_d;\n"
         "   --box defaults to the policy's, else Table 1: 14,24,0.6; file formats: docs/formats.md)\n";
}

namespace {

const char* const kControllerOptions =
    "  --controller KIND        irl (a critic policy), plos, nlgl or bs (baselines, default gains)\n"
    "  --policy FILE            irl: a policy file (curvetrack-offline train, the learner's output_policy)\n"
    "  --weights w1,...,wn      irl: critic weights instead of --policy\n"
    "  --basis NAME             with --weights: paper9 (default), trig9, ...\n"
    "  --basis-params p1,...    parameters of that basis (trig9: L [m])\n"
    "  --vd V                   VTP speed [m/s]; default: the policy file's v_d, else the path file's\n"
    "  --box VMIN,VMAX,WMAX     input box [m/s, m/s, rad/s]; default: the policy file's, else 14,24,0.6 (Table 1)\n"
    "  --dt DT                  control period [s] (default 0.02)\n";

}  // namespace

std::string command_help(const std::string& command)
{
  if (command == "episode")
    return std::string(
               "usage: curvetrack-offline episode --path FILE --controller KIND [options] --out run.csv\n\n"
               "One closed-loop episode on the kinematic model (46), one CSV row per control step:\n"
               "  ") +
           kCsvHeader +
           "\n\noptions:\n"
           "  --path FILE              path file (docs/formats.md)\n" +
           kControllerOptions +
           "  --e0 XE,YE,PSIE          initial Frenet error [m, m, rad] (default 0,0,0)\n"
           "  --s0 S                   initial VTP arc length [m] (default 0)\n"
           "  --duration T             [s] (default 60)\n"
           "  --out FILE               the CSV written\n";
  if (command == "train")
    return "usage: curvetrack-offline train --config FILE [--out POLICY.yaml]\n\n"
           "IRL policy iteration on the kinematic model, as configured by FILE; writes the policy file.\n\n"
           "options:\n"
           "  --config FILE            training configuration (YAML, keys below; relative files: relative to it)\n"
           "  --out FILE               where the policy goes (default: the config's `output`); give one outside\n"
           "                           deploy/ to keep the shipped policies (deploy/policies/) unchanged\n\n"
           "configuration keys (docs/formats.md; unknown keys are refused):\n"
           "  path                     path file (required)\n"
           "  output                   policy file written (default: none unless --out)\n"
           "  basis, basis_params      critic basis (required): paper9, trig9 [L m], ...\n"
           "  initial                  lqr, or a list of initial weights W(0)\n"
           "  rule                     least_squares | gradient (alpha, passes)\n"
           "  max_condition, ridge     least squares: refuse an ill-conditioned batch; proximal pull\n"
           "  batch_size, interval     samples N per evaluation; IRL interval T [s]\n"
           "  sample_spacing, dt       time between sample starts [s]; control period [s]\n"
           "  episode_duration         [s]; cut_radius [m]: episodes are cut beyond |x_e| or |y_e|\n"
           "  starts                   {x_e, y_e, psi_e}: random initial errors within +-these\n"
           "  fixed_starts             the same starts for every evaluation (true/false)\n"
           "  max_iterations, tolerance, relative_tolerance, max_refused, seed\n"
           "  v_d                      VTP speed [m/s] (default: the path file's)\n"
           "  box                      {v_min, v_max, w_max} input box\n"
           "  Q, R                     cost weights (3x3, 2x2)\n"
           "  probe_starts             admissibility probe of W(0) from this many starts (0: none)\n";
  if (command == "evaluate")
    return std::string(
               "usage: curvetrack-offline evaluate --path FILE [--controller KIND] [options]\n\n"
               "Flies the controller from --starts random initial errors (|x_e|, |y_e| <= 50 m, |psi_e| <= pi)\n"
               "on the kinematic model and prints how many converge (|y_e| < 2 m held), the cost J and the\n"
               "commands outside the box; the first output lines say which v_d and box were flown and why.\n\n"
               "options:\n"
               "  --path FILE              path file (docs/formats.md)\n") +
           kControllerOptions +
           "  --starts N               number of random starts (default 200)\n"
           "  --seed S                 seed of the starts (default 1)\n"
           "  --cost-q Q1,Q2,Q3        J with this diagonal Q instead of the controller's own cost (irl: its\n"
           "  --cost-r R1,R2           policy's; baselines: Table 1), to compare policies of different costs\n";
  if (command == "fly")
    return "usage: curvetrack-offline fly --path FILE [options]\n\n"
           "One flight of the services' loop (the sim's, estimator's and controller's logic classes) in one\n"
           "process, in the lockstep order; prints the flight metrics (docs/method.md, section 4).\n\n"
           "options:\n"
           "  --path FILE              mission path file (docs/formats.md)\n"
           "  --controller KIND        irl, plos, nlgl, bs or npfg (default: the controller parameters' kind)\n"
           "  --policy FILE            irl: the policy flown (default: the LQR initial policy)\n"
           "  --sim-params FILE        curvetrack-sim parameters (ROS 2 params file); --sim-set 'k:=v;...'\n"
           "  --controller-params FILE curvetrack-controller parameters; --controller-set 'k:=v;...'\n"
           "  --box VMIN,VMAX,WMAX     input box (default 10,18,0.6, the HIL box); --vd V (default: the path's)\n"
           "  --wind E,N               steady wind [m/s]; --gusts none|light|moderate; --seed S (default 7)\n"
           "  --duration T             [s] (default 200); --start OFFSET,HEADING: metres left of the path's\n"
           "                           start and heading error [rad] (default 30,0.5)\n"
           "  --state ekf|perfect      the estimator's state (default) or the truth\n"
           "  --model fixed_wing|kinematic   (default fixed_wing)\n"
           "  --csv FILE               one row per control step\n";
  return "";
}

int run_episode(const Options& o, std::ostream& out)
{
  ChosenController c = choose_controller(o, "");
  learning::EpisodeSettings es;
  const double file_v_d = path::load_path_file(o.text("path")).v_d;
  es.v_d = o.number("vd", c.policy_v_d > 0 ? c.policy_v_d : file_v_d);
  const path::PathFile pf = load_checked_path(o, c, es.v_d, c.controller->box());
  if (o.has("e0")) {
    const std::vector<double> e = o.numbers("e0", 3);
    es.e0 = {e[0], e[1], e[2]};
  }
  es.s0 = o.number("s0", 0.0);
  if (!pf.path.closed() && (es.s0 < 0.0 || es.s0 > pf.path.length()))
    throw UsageError("--s0: must lie in [0, " + std::to_string(pf.path.length()) + "] on this open path");
  es.dt = o.number("dt", 0.02);
  es.duration = o.number("duration", 60.0);
  if (!(es.dt > 0.0) || !(es.duration > 0.0) || es.duration / es.dt > 1e8) throw UsageError("--dt and --duration must be > 0 (and not absurdly many steps)");
  es.cost = c.cost;
  es.record = true;
  const std::string out_file = o.text("out");
  const learning::EpisodeRunner runner(pf.path);
  const learning::EpisodeResult r = runner.run(*c.controller, es);
  std::ofstream csv(out_file);
  if (!csv) throw InputError(out_file, "", 0, "cannot write the CSV file");
  csv << kCsvHeader << "\n" << std::setprecision(10);
  for (const learning::EpisodeRow& w : r.rows)
    csv << w.t << ',' << w.x << ',' << w.y << ',' << w.psi << ',' << w.s << ',' << w.x_d << ',' << w.y_d << ',' << w.psi_d << ',' << w.kappa_d
        << ',' << w.x_e << ',' << w.y_e << ',' << w.psi_e << ',' << w.u_v << ',' << w.u_w << ',' << w.cost << '\n';
  if (!csv) throw InputError(out_file, "", 0, "error while writing the CSV file");
  out << "controller: " << c.description << "\n"
      << "steps: " << r.rows.size() << "  J: " << r.cost << "  final error: " << join(r.final_error) << "  commands outside box: " << r.outside_box
      << (r.path_end ? "  (VTP reached the end of the open path)" : "") << "\n"
      << "wrote " << out_file << "\n";
  return 0;
}

int run_evaluate(const Options& o, std::ostream& out)
{
  ChosenController c = choose_controller(o, "irl");
  learning::TrackingSettings ts;
  const double file_v_d = path::load_path_file(o.text("path")).v_d;
  ts.v_d = o.number("vd", c.policy_v_d > 0 ? c.policy_v_d : file_v_d);
  const path::PathFile pf = load_checked_path(o, c, ts.v_d, c.controller->box());
  const long starts = o.integer("starts", 200);
  if (starts < 1 || starts > 1000000) throw UsageError("--starts: expected 1..1000000");
  ts.starts = static_cast<int>(starts);
  const long seed = o.integer("seed", 1);
  if (seed < 0) throw UsageError("--seed: must be >= 0");
  ts.seed = static_cast<std::uint64_t>(seed);
  ts.dt = o.number("dt", 0.02);
  if (!(ts.dt > 0.0) || ts.dt > 1.0) throw UsageError("--dt: expected 0 < dt <= 1");
  ts.cost = c.cost;
  // J measured with another cost than the controller's own (two policies learnt for different
  // costs compared on one yardstick); the controller still flies its own.
  std::string cost_source = c.controller->kind() == control::ControllerKind::kIrl ? "the policy's own" : "Table 1";
  if (o.has("cost-q")) {
    const std::vector<double> q = o.numbers("cost-q", 3);
    ts.cost.Q = Eigen::Vector3d(q[0], q[1], q[2]).asDiagonal();
    cost_source = "--cost-q/--cost-r";
  }
  if (o.has("cost-r")) {
    const std::vector<double> r = o.numbers("cost-r", 2);
    ts.cost.r = Eigen::Vector2d(r[0], r[1]);
    cost_source = "--cost-q/--cost-r";
  }
  if (const std::string why = ts.cost.validation_error(); !why.empty()) throw UsageError("--cost-q/--cost-r: " + why);
  const learning::EpisodeRunner runner(pf.path);
  const learning::TrackingSummary s = learning::evaluate_tracking(runner, *c.controller, learning::random_starts(pf.path, ts), ts);
  const learning::StartOutcome& worst = s.outcomes[s.worst_index];
  const InputBox& box = c.controller->box();
  const std::string v_d_source = o.has("vd") ? "--vd" : c.policy_v_d > 0 ? "the policy file" : "the path file";
  out << std::setprecision(6) << "controller: " << c.description << "\n"
      << "path: " << o.text("path") << "  starts: " << ts.starts << "  seed: " << ts.seed << "\n"
      << "v_d: " << ts.v_d << " m/s (from " << v_d_source << ")  box: " << box.v_min << " <= u_v <= " << box.v_max
      << " m/s, |u_w| <= " << box.w_max << " rad/s (from " << c.box_source << ")\n"
      << "converged: " << s.fraction_converged << " (" << s.converged << "/" << ts.starts << ", |y_e| < "
      << ts.y_tolerance << " m from some t <= " << ts.converge_within << " s until " << ts.converge_within + ts.hold
      << " s)\n"
      << "bounded: " << s.fraction_bounded << " (max(|x_e|, |y_e|) <= " << ts.bounded_radius << " m throughout)\n"
      << "cost of J: " << cost_source << " (Q diag " << ts.cost.Q(0, 0) << ", " << ts.cost.Q(1, 1) << ", "
      << ts.cost.Q(2, 2) << ", R diag " << ts.cost.r(0) << ", " << ts.cost.r(1) << ")\n"
      << "mean J: " << s.mean_cost << "  worst J: " << worst.cost << " (start " << s.worst_index
      << ": e0 = " << join(worst.start.e0) << ", s0 = " << worst.start.s0 << ")\n"
      << "mean time to converge: " << s.mean_converge_time << " s  commands outside box: " << s.outside_box << "\n";
  return 0;
}

int run_train(const Options& o, std::ostream& out)
{
  learning::TrainingConfig cfg = learning::load_training_config(o.text("config"));
  const path::PathFile pf = path::load_path_file(cfg.path_file);
  if (!cfg.v_d_given) cfg.settings.v_d = pf.v_d;
  try {
    path::validate_for_box(pf.path, cfg.settings.v_d, cfg.settings.box);
  } catch (const std::invalid_argument& e) {
    if (cfg.v_d_given) throw InputError(o.text("config"), "v_d", cfg.v_d_line, e.what());
    throw InputError(cfg.path_file, "v_d", pf.v_d_line, e.what());
  }
  const std::string output = o.text("out", cfg.output_file);
  const learning::PolicyIteration pi(pf.path, cfg.basis, cfg.settings);
  const Eigen::VectorXd W0 = cfg.initial_lqr ? learning::lqr_initial_weights(*cfg.basis, cfg.settings.v_d, cfg.settings.cost) : cfg.initial_weights;
  out << std::setprecision(6) << "basis: " << cfg.basis->name() << "  rule: " << learning::to_string(cfg.settings.rule) << "  N: " << cfg.settings.batch_size
      << "  T: " << cfg.settings.interval << " s  seed: " << cfg.settings.seed << "\n"
      << "k=0 W=" << join(W0) << " (" << (cfg.initial_lqr ? "LQR" : "given") << ")\n";
  if (cfg.probe_starts > 0) {
    const learning::TrackingSummary probe = pi.probe(W0, cfg.probe_starts, cfg.settings.seed + 1000003);
    out << "admissibility probe of W(0): " << probe.converged << " of " << cfg.probe_starts << " starts converge, "
        << probe.bounded << " of " << cfg.probe_starts << " stay within " << learning::TrackingSettings{}.bounded_radius
        << " m, mean J " << probe.mean_cost << "\n";
  }
  const learning::TrainingResult result = pi.run(W0, [&](const learning::IterationRecord& r) {
    out << "k=" << r.k << " W=" << join(r.weights) << " |dW|=" << r.delta << " |dW|/|W|=" << r.relative_delta << " samples=" << r.samples << " cond=" << r.condition
        << " residual=" << r.residual << " episodes=" << r.episodes << " cut=" << r.cut_episodes;
    if (!r.accepted) out << " REFUSED: " << r.reason;
    out << std::endl;
  });
  out << (result.converged ? "converged" : (result.failed ? "FAILED (too many refused batches)" : "not converged")) << " after " << result.iterations
      << " iterations\n";
  if (!output.empty()) {
    learning::PolicyFile pfile;
    pfile.policy = pi.policy(result.weights);
    pfile.v_d = cfg.settings.v_d;
    pfile.iteration = result.history.empty() ? 0 : result.history.back().k;
    pfile.converged = result.converged;
    pfile.residual = result.residual;
    learning::save_policy_file(pfile, output, "written by: curvetrack-offline train --config " + o.text("config") +
                                                  (result.converged ? "" : "\nWARNING: training did not converge"));
    out << "wrote " << output << "\n";
  }
  return 0;
}

int run_offline(int argc, char** argv, std::ostream& out, std::ostream& err)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  service::Logger log("curvetrack-offline", out, err);  // the one logger's format, on these streams
  try {
    if (args.size() == 2 && args[0] == "help" && !command_help(args[1]).empty()) {
      out << command_help(args[1]);
      return 0;
    }
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      (args.empty() ? err : out) << usage();
      return args.empty() ? service::kExitBadInput : service::kExitSuccess;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command_help(command).empty())
      throw UsageError("unknown command '" + command + "' (expected episode, train, evaluate or fly)");
    for (const std::string& a : rest)
      if (a == "--help" || a == "-h") {
        out << command_help(command);
        return 0;
      }
    if (command == "episode")
      return run_episode(Options(rest, {"path", "controller", "weights", "basis", "basis-params", "policy", "e0", "s0", "vd", "box", "dt", "duration", "out"}), out);
    if (command == "train") return run_train(Options(rest, {"config", "out"}), out);
    if (command == "evaluate")
      return run_evaluate(Options(rest, {"path", "controller", "weights", "basis", "basis-params", "policy", "starts",
                                         "seed", "vd", "box", "dt", "cost-q", "cost-r"}),
                          out);
    if (command == "fly") {
      std::vector<std::string> keys;
      for (const char* const* k = kFlyOptions; *k; ++k) keys.emplace_back(*k);
      return run_fly(Options(rest, keys), out);
    }
    throw UsageError("unknown command '" + command + "' (expected episode, train, evaluate or fly)");
  } catch (const UsageError& e) {
    log.write(service::LogLevel::kError, e.what());
    err << usage();
    return service::kExitBadInput;
  } catch (const InputError& e) {
    log.write(service::LogLevel::kError, e.what());
    return service::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    log.write(service::LogLevel::kError, e.what());
    return service::kExitBadInput;
  } catch (const std::exception& e) {
    log.write(service::LogLevel::kError, e.what());
    return service::kExitFailure;
  }
}

}  // namespace curvetrack::offline
