#include "controller/controller_params.hpp"


#include "control/critic_basis.hpp"
#include "names/names.hpp"

namespace curvetrack::controller {

config::Schema ControllerParams::schema()
{
  // Every default is the struct's (controller_params.hpp), so the two cannot drift apart.
  const ControllerParams d;
  config::Schema s("controller", "Onboard path tracking: learned policy (irl) or a baseline (plos, nlgl, bs, npfg).");
  s.add_string_list("vehicles", {},
                    "vehicle namespaces this process controls, each on its own topics, e.g. [/uav1, /uav2]; empty: the "
                    "node's namespace");
  s.add_string("kind", control::to_string(d.kind), "controller law").one_of(control::controller_kinds());
  s.add_string("policy_file", d.policy_file,
               "irl: policy YAML flown from the start; relative to the params file; empty = LQR initial policy");
  s.add_string("basis", d.basis, "irl without policy_file: critic basis of the LQR initial policy");
  s.add_double_list("basis_params", d.basis_params, "1", "parameters of that basis (trig9: [L m])");
  s.add_double_list("q_diag", d.q_diag, "1", "irl without policy_file: state cost Q diagonal of the LQR initial policy")
      .size(3)
      .min(0.0);
  s.add_double_list("r_diag", d.r_diag, "1", "irl without policy_file: input cost R diagonal of the LQR initial policy")
      .size(2)
      .greater_than(0.0);
  s.add_double_list("tracking_cost.q_diag", d.tracking_q_diag, "1",
                    "Q of control/tracking's cost_rate, for every kind (Table 1: I3)")
      .size(3)
      .min(0.0);
  s.add_double_list("tracking_cost.r_diag", d.tracking_r_diag, "1",
                    "R of control/tracking's cost_rate, for every kind (Table 1: I2)")
      .size(2)
      .greater_than(0.0);
  s.add_string("feedforward", control::to_string(d.feedforward.mode),
               "u_bar for every kind: paper (v_d, v_d kappa) or wind_aware (holds the VTP's ground track in the "
               "estimated wind)")
      .one_of({"paper", "wind_aware"});
  s.add_double("feedforward_preview", d.feedforward.preview, "s",
               "curvature of the feed-forward taken v_d * this ahead of the VTP (inner-loop lag); 0 = at the VTP")
      .range(0.0, 10.0);
  s.add_double("feedforward_speed_margin", d.feedforward.speed_margin, "m/s",
               "wind_aware: u_bar airspeed kept this far inside the box")
      .range(0.0, 10.0);
  s.add_double("feedforward_rate_margin", d.feedforward.rate_margin, "rad/s",
               "wind_aware: u_bar heading rate kept this far inside the box")
      .range(0.0, 1.0);
  s.add_double("sample_interval", d.sample_interval, "s", "IRL interval T").range(0.001, 60.0);
  s.add_double("sample_spacing", d.sample_spacing, "s", "time between IRL sample starts; <= T: back to back")
      .range(0.0, 600.0);
  s.add_bool("publish_samples", d.publish_samples, "irl: publish learning/samples");
  s.add_double("control_period", d.control_period, "s", "grid of the stale-state watchdog (the sim's dt in lockstep)")
      .range(0.001, 1.0);
  s.add_double("state_timeout", d.state_timeout, "s", "state older than this (on the service clock) -> safe command")
      .range(0.001, 60.0);
  s.add_string("heading_source", d.heading_source,
               "angle of the tracking error: heading (paper) or course (ground velocity)")
      .one_of({"heading", "course"});
  s.add_string("vtp", d.vtp == TargetMode::kProgress ? "progress" : "time",
               "target point: time (the paper's VTP, s = s0 + v_d t) or progress (beyond the paper: keeps to the "
               "vehicle's along-track progress, path/progress_target.hpp)")
      .one_of({"time", "progress"});
  s.add_double("vtp_progress_gain", d.progress_target.gain, "1/s",
               "vtp progress: decay rate k of the along-track error")
      .range(0.01, 10.0);
  s.add_double("lag_lead", d.lag_lead, "s",
               "every kind: the law sees the error led this far ahead over the autopilot's heading-rate lag, from "
               "the estimated heading rate and ground velocity (beyond the paper, control/lag_lead.hpp); 0 = the "
               "paper's error")
      .range(0.0, 2.0);
  s.add_double("heading_rate_cost", d.heading_rate_cost, "s^2",
               "irl samples: weight w of a running cost w (r - u_bar_w)^2 on the estimated heading rate's deviation "
               "from the feed-forward, added to the state cost the IRL samples integrate (beyond the paper, "
               "control/cost.hpp); 0 = the paper's cost")
      .range(0.0, 1.0e4);
  s.add_double("max_step_gap", d.max_step_gap, "s", "a gap between states longer than this drops the open IRL interval")
      .range(0.001, 60.0);
  return s;
}

ControllerParams ControllerParams::from(const config::ParameterSet& p)
{
  ControllerParams c;
  for (const std::string& v : p.get_string_list("vehicles")) {
    try {
      const std::string ns = names::normalize_namespace(v);
      for (const std::string& seen : c.vehicles)
        if (seen == ns) throw p.error("vehicles", "vehicle '" + ns + "' is listed twice");
      c.vehicles.push_back(ns);
    } catch (const names::NameError& e) {
      throw p.error("vehicles", std::string("bad vehicle namespace '") + v + "': " + e.what());
    }
  }
  c.kind = control::parse_controller_kind(p.get_string("kind"));
  c.policy_file = p.get_path("policy_file");
  c.basis = p.get_string("basis");
  c.basis_params = p.get_double_list("basis_params");
  try {
    control::make_basis(c.basis, c.basis_params);
  } catch (const std::exception& e) {
    throw p.error("basis", e.what());
  }
  c.q_diag = p.get_double_list("q_diag");
  c.r_diag = p.get_double_list("r_diag");
  c.tracking_q_diag = p.get_double_list("tracking_cost.q_diag");
  c.tracking_r_diag = p.get_double_list("tracking_cost.r_diag");
  c.feedforward.mode = control::parse_feedforward_mode(p.get_string("feedforward"));
  c.feedforward.preview = p.get_double("feedforward_preview");
  c.feedforward.speed_margin = p.get_double("feedforward_speed_margin");
  c.feedforward.rate_margin = p.get_double("feedforward_rate_margin");
  c.sample_interval = p.get_double("sample_interval");
  c.sample_spacing = p.get_double("sample_spacing");
  c.publish_samples = p.get_bool("publish_samples");
  c.control_period = p.get_double("control_period");
  c.state_timeout = p.get_double("state_timeout");
  if (c.state_timeout <= c.control_period) throw p.error("state_timeout", "must be longer than control_period");
  c.heading_source = p.get_string("heading_source");
  c.max_step_gap = p.get_double("max_step_gap");
  c.lag_lead = p.get_double("lag_lead");
  c.heading_rate_cost = p.get_double("heading_rate_cost");
  c.vtp = p.get_string("vtp") == "progress" ? TargetMode::kProgress : TargetMode::kTime;
  c.progress_target.gain = p.get_double("vtp_progress_gain");
  if (!c.policy_file.empty() && c.kind != control::ControllerKind::kIrl)
    throw p.error("policy_file", "only the irl kind flies a policy file");
  return c;
}

}  // namespace curvetrack::controller
