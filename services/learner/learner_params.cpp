#include "learner/learner_params.hpp"


#include "control/critic_basis.hpp"
#include "names/names.hpp"

namespace curvetrack::learner {

config::Schema LearnerParams::schema()
{
  // Every default is the struct's (learner_params.hpp), so the two cannot drift apart.
  const LearnerParams d;
  config::Schema s("learner", "Ground-station IRL policy iteration: samples in, one shared policy out.");
  s.add_string_list("vehicles", d.vehicles, "vehicle namespaces to learn from (one shared policy)").min_size(1);
  s.add_string("basis", d.basis, "critic basis (control::make_basis)");
  s.add_double_list("basis_params", d.basis_params, "1", "basis parameters (trig9: [L m])");
  s.add_string("initial_policy_file", d.initial_policy_file,
               "initial policy YAML; empty = LQR initial policy; relative to the params file");
  s.add_string("rule", learning::to_string(d.rule), "policy evaluation rule").one_of({"least_squares", "gradient"});
  s.add_double("alpha", d.gradient.alpha, "1", "gradient rule (44): learning rate").greater_than(0.0);
  s.add_int("passes", d.gradient.passes, "1", "gradient rule: applications of (44) per batch").range(1, 1000);
  s.add_double("max_condition", d.least_squares.max_condition, "1",
               "least squares: refuse a batch above this condition number")
      .greater_than(1.0);
  s.add_double("min_samples_per_weight", d.least_squares.min_samples_per_weight, "1",
               "least squares: refuse a batch with fewer samples per weight")
      .min(1.0);
  s.add_double("ridge", d.least_squares.ridge, "1", "least squares: Tikhonov pull towards the previous weights")
      .min(0.0);
  s.add_double(
       "rho_scale", d.least_squares.rho_scale, "1",
       "least squares: > 0 weighs each residual 1 / (1 + |rho| / rho_scale) (near field not swamped by transients)")
      .min(0.0);
  s.add_int("batch_size", d.batch_size, "1", "samples N per policy evaluation").range(1, 1000000);
  s.add_int("max_iterations", d.max_iterations, "1", "policy iterations before stopping").range(1, 100000);
  s.add_double("tolerance", d.tolerance, "1", "converged when ||W(k+1) - W(k)|| < tolerance").greater_than(0.0);
  s.add_bool("relative_tolerance", d.relative_tolerance, "converged on ||dW|| / ||W(k+1)|| < tolerance (scale-free)");
  s.add_bool("fixed_starts", d.fixed_starts,
             "training: every policy version flies the same sequence of starts (common random numbers)");
  s.add_int("max_refused", d.max_refused, "1", "consecutive refused batches before giving up").range(1, 1000);
  s.add_double_list("q_diag", d.q_diag, "1", "state cost Q diagonal").size(3).min(0.0);
  s.add_double_list("r_diag", d.r_diag, "1", "input cost R diagonal").size(2).greater_than(0.0);
  s.add_string("output_policy", d.output_policy, "final policy YAML; relative to the params file; empty = not written");
  s.add_string("checkpoint_file", d.checkpoint_file, "checkpoint written atomically every iteration; empty = none");
  s.add_bool("resume", d.resume, "start from checkpoint_file when it exists");
  s.add_bool("training", d.training, "orchestrate episodes: sim/command resets with random initial errors");
  s.add_double("episode_duration", d.episode_duration, "s", "training: episode length in sim time").greater_than(0.0);
  s.add_double("cut_radius", d.cut_radius, "m", "episode ends (and samples are cut) beyond |x_e| or |y_e|")
      .greater_than(0.0);
  s.add_double("starts.x_e", d.starts.x_e, "m", "training: initial |x_e| <= this").min(0.0);
  s.add_double("starts.y_e", d.starts.y_e, "m", "training: initial |y_e| <= this").min(0.0);
  s.add_double("starts.psi_e", d.starts.psi_e, "rad", "training: initial |psi_e| <= this")
      .range(0.0, 3.141592653589793);
  s.add_int("seed", static_cast<std::int64_t>(d.seed), "1", "training: seed of the initial errors").min(0);
  s.add_double("reset_retry", d.reset_retry, "s", "training: resend a reset not acknowledged within this wall time")
      .greater_than(0.0);
  s.add_bool("exit_when_done", d.exit_when_done, "exit once converged or at max_iterations (ends an experiment phase)");
  s.add_int("probe.episodes", d.probe.episodes, "1",
            "training: episodes flown with the initial policy before learning, to report the fraction that converge (0 "
            "= none)")
      .range(0, 100000);
  s.add_double("probe.duration", d.probe.duration, "s", "training: sim time of one probe episode").greater_than(0.0);
  s.add_double("probe.y_tolerance", d.probe.y_tolerance, "m", "probe: converged when |y_e| stays below this ...")
      .greater_than(0.0);
  s.add_double("probe.hold", d.probe.hold, "s", "... for the last probe.hold seconds of the episode (< probe.duration)")
      .greater_than(0.0);
  s.add_string("improvement", d.safeguarded ? "safeguarded" : "plain",
               "plain: the fitted critic's policy is the next version; safeguarded: a candidate kept only if its batch "
               "costs less and tracks no worse")
      .one_of({"plain", "safeguarded"});
  s.add_double("safeguard.initial_step", d.safeguard.initial_step, "1",
               "safeguarded: first candidate's step towards the fit")
      .range(1e-6, 1.0);
  s.add_double("safeguard.min_step", d.safeguard.min_step, "1", "safeguarded: below this step the incumbent is final")
      .range(1e-6, 1.0);
  s.add_double("safeguard.tracking_tolerance", d.safeguard.tracking_tolerance, "1",
               "safeguarded: relative slack on the tracking-region cost rate")
      .range(0.0, 10.0);
  s.add_double_list("safeguard.tracking_region",
                    {d.safeguard.region.x_e, d.safeguard.region.y_e, d.safeguard.region.psi_e}, "m, m, rad",
                    "safeguarded: |x_e|, |y_e|, |psi_e| of the path-following samples")
      .size(3)
      .greater_than(0.0);
  s.add_double_list("episode_wind", {}, "m/s",
                    "training: [min, max] steady wind speed of each episode, random direction; empty = the sim's wind");
  s.add_string("episode_gusts", "none", "training with episode_wind: Dryden gusts of each episode (own seed per start)")
      .one_of({"none", "light", "moderate"});
  return s;
}

LearnerParams LearnerParams::from(const config::ParameterSet& p)
{
  LearnerParams l;
  l.vehicles.clear();
  for (const std::string& v : p.get_string_list("vehicles")) {
    try {
      l.vehicles.push_back(names::normalize_namespace(v));
    } catch (const std::exception& e) {
      throw p.error("vehicles", e.what());
    }
  }
  l.basis = p.get_string("basis");
  l.basis_params = p.get_double_list("basis_params");
  try {
    control::make_basis(l.basis, l.basis_params);
  } catch (const std::exception& e) {
    throw p.error("basis", e.what());
  }
  l.initial_policy_file = p.get_path("initial_policy_file");
  l.rule = learning::parse_update_rule(p.get_string("rule"));
  l.gradient.alpha = p.get_double("alpha");
  l.gradient.passes = static_cast<int>(p.get_int("passes"));
  l.least_squares.max_condition = p.get_double("max_condition");
  l.least_squares.min_samples_per_weight = p.get_double("min_samples_per_weight");
  l.least_squares.ridge = p.get_double("ridge");
  l.least_squares.rho_scale = p.get_double("rho_scale");
  l.batch_size = static_cast<int>(p.get_int("batch_size"));
  const int basis_size = control::make_basis(l.basis, l.basis_params)->size();
  if (l.rule == learning::UpdateRule::least_squares && l.batch_size < l.least_squares.min_samples_per_weight * basis_size)
    throw p.error("batch_size", "least squares needs at least min_samples_per_weight x basis size = " +
                                    std::to_string(static_cast<int>(l.least_squares.min_samples_per_weight * basis_size)) + " samples");
  l.max_iterations = static_cast<int>(p.get_int("max_iterations"));
  l.tolerance = p.get_double("tolerance");
  l.relative_tolerance = p.get_bool("relative_tolerance");
  l.fixed_starts = p.get_bool("fixed_starts");
  l.max_refused = static_cast<int>(p.get_int("max_refused"));
  l.q_diag = p.get_double_list("q_diag");
  l.r_diag = p.get_double_list("r_diag");
  l.output_policy = p.get_path("output_policy");
  l.checkpoint_file = p.get_path("checkpoint_file");
  l.resume = p.get_bool("resume");
  l.training = p.get_bool("training");
  l.episode_duration = p.get_double("episode_duration");
  l.cut_radius = p.get_double("cut_radius");
  l.starts.x_e = p.get_double("starts.x_e");
  l.starts.y_e = p.get_double("starts.y_e");
  l.starts.psi_e = p.get_double("starts.psi_e");
  l.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  l.reset_retry = p.get_double("reset_retry");
  l.exit_when_done = p.get_bool("exit_when_done");
  l.probe.episodes = static_cast<int>(p.get_int("probe.episodes"));
  l.probe.duration = p.get_double("probe.duration");
  l.probe.y_tolerance = p.get_double("probe.y_tolerance");
  l.probe.hold = p.get_double("probe.hold");
  l.probe.cut_radius = l.cut_radius;
  if (!(l.probe.hold < l.probe.duration)) throw p.error("probe.hold", "must be shorter than probe.duration");
  l.safeguarded = p.get_string("improvement") == "safeguarded";
  l.safeguard.initial_step = p.get_double("safeguard.initial_step");
  l.safeguard.min_step = p.get_double("safeguard.min_step");
  if (!(l.safeguard.min_step <= l.safeguard.initial_step))
    throw p.error("safeguard.min_step", "must not exceed safeguard.initial_step");
  l.safeguard.tracking_tolerance = p.get_double("safeguard.tracking_tolerance");
  const std::vector<double>& region = p.get_double_list("safeguard.tracking_region");
  l.safeguard.region = learning::TrackingRegion{region[0], region[1], region[2]};
  if (l.safeguarded && !l.fixed_starts)
    throw p.error(
        "improvement",
        "safeguarded needs fixed_starts: true (a candidate is compared with the incumbent on the same starts)");
  const std::vector<double>& wind = p.get_double_list("episode_wind");
  if (!wind.empty()) {
    if (wind.size() != 2 || !(wind[0] >= 0.0 && wind[1] >= wind[0] && wind[1] <= 40.0))
      throw p.error("episode_wind", "expected [min, max] with 0 <= min <= max <= 40 m/s");
    EpisodeAir air;
    air.wind_min = wind[0];
    air.wind_max = wind[1];
    const std::string g = p.get_string("episode_gusts");
    namespace codes = curvetrack_msgs::msg::SimCommand_Constants;
    air.gusts = g == "light" ? codes::GUSTS_LIGHT : g == "moderate" ? codes::GUSTS_MODERATE : codes::GUSTS_NONE;
    l.episode_air = air;
  } else if (!p.is_default("episode_gusts")) {
    throw p.error("episode_gusts", "only applies with episode_wind");
  }
  return l;
}

}  // namespace curvetrack::learner
