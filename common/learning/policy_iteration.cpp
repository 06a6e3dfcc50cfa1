#include "learning/policy_iteration.hpp"

#include <cmath>
#include <stdexcept>

#include "learning/lqr.hpp"

namespace curvetrack::learning {

void PolicyIterationSettings::validate() const
{
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("policy iteration: ") + what);
  };
  gradient.validate();
  least_squares.validate();
  starts.validate();
  require(batch_size >= 1, "batch_size must be >= 1");
  require(dt > 0.0 && interval > 0.0 && episode_duration > interval, "need dt > 0, interval > 0 and episode_duration > interval");
  require(std::abs(interval / dt - std::round(interval / dt)) < 1e-6, "interval must be a multiple of dt");
  require(sample_spacing >= 0.0, "sample_spacing must be >= 0");
  require(cut_radius > 0.0, "cut_radius must be > 0");
  require(max_iterations >= 1, "max_iterations must be >= 1");
  require(tolerance > 0.0, "tolerance must be > 0");
  require(max_refused >= 1, "max_refused must be >= 1");
  require(v_d > 0.0, "v_d must be > 0");
  if (const std::string why = cost.validation_error(); !why.empty()) throw std::invalid_argument("policy iteration: " + why);
  if (const std::string why = box.validation_error(); !why.empty()) throw std::invalid_argument("policy iteration: " + why);
  require(box.v_min < v_d && v_d < box.v_max, "v_d must lie strictly inside the speed box (Assumption 1)");
}

PolicyIteration::PolicyIteration(const path::Path& path, std::shared_ptr<const control::CriticBasis> basis, PolicyIterationSettings settings)
    : runner_(path), basis_(std::move(basis)), settings_(settings)
{
  if (!basis_) throw std::invalid_argument("policy iteration: no basis");
  settings_.validate();
}

control::CriticPolicy PolicyIteration::policy(const Eigen::VectorXd& W) const
{
  control::CriticPolicy p;
  p.basis = basis_;
  p.weights = W;
  p.cost = settings_.cost;
  p.box = settings_.box;
  return p;
}

std::vector<IrlSample> PolicyIteration::collect(const Eigen::VectorXd& W, std::uint32_t version, StartSampler& sampler, std::size_t* episodes,
                                                std::size_t* cut) const
{
  control::IrlController controller(policy(W));
  BatchAssembler batch(static_cast<std::size_t>(settings_.batch_size));
  batch.set_version(version);
  std::size_t n_episodes = 0, n_cut = 0;
  const double reserve = settings_.v_d * settings_.episode_duration;
  while (!batch.ready()) {
    const TrackingStart start = sampler.next(reserve);
    EpisodeSettings es;
    es.dt = settings_.dt;
    es.duration = settings_.episode_duration;
    es.v_d = settings_.v_d;
    es.s0 = start.s0;
    es.e0 = start.e0;
    es.cost = settings_.cost;
    es.cut_radius = settings_.cut_radius;
    es.sample_interval = settings_.interval;
    es.sample_spacing = settings_.sample_spacing;
    es.policy_version = version;
    const EpisodeResult r = runner_.run(controller, es);
    ++n_episodes;
    if (r.cut) ++n_cut;
    for (const IrlSample& s : r.samples) {
      if (batch.ready()) break;
      batch.add(s);
    }
    if (n_episodes > 100000) throw std::runtime_error("policy iteration: episodes yield no samples");
  }
  if (episodes) *episodes = n_episodes;
  if (cut) *cut = n_cut;
  return batch.take();
}

TrainingResult PolicyIteration::run(const Eigen::VectorXd& W0, const std::function<void(const IterationRecord&)>& on_iteration) const
{
  if (W0.size() != basis_->size()) throw std::invalid_argument("policy iteration: initial weights do not match the basis size");
  StartSampler sampler(runner_.path(), settings_.starts, settings_.seed);
  TrainingResult out;
  Eigen::VectorXd W = W0;
  std::uint32_t version = 0;
  int refused = 0;
  for (int it = 0; it < settings_.max_iterations; ++it) {
    IterationRecord rec;
    if (settings_.fixed_starts) sampler = StartSampler(runner_.path(), settings_.starts, settings_.seed);
    const std::vector<IrlSample> batch = collect(W, version, sampler, &rec.episodes, &rec.cut_episodes);
    const EvaluationResult ev = settings_.rule == UpdateRule::gradient ? evaluate_gradient(*basis_, W, batch, settings_.gradient)
                                                                       : evaluate_least_squares(*basis_, W, batch, settings_.least_squares);
    rec.samples = ev.samples;
    rec.condition = ev.condition;
    rec.residual = ev.relative_residual;
    rec.accepted = ev.accepted;
    rec.reason = ev.reason;
    rec.delta = (ev.weights - W).norm();
    rec.relative_delta = rec.delta / std::max(ev.weights.norm(), 1e-300);
    rec.k = static_cast<int>(version) + (ev.accepted ? 1 : 0);
    rec.weights = ev.weights;
    out.iterations = it + 1;
    if (!ev.accepted) {
      if (on_iteration) on_iteration(rec);
      out.history.push_back(rec);
      if (++refused >= settings_.max_refused) {
        out.failed = true;
        break;
      }
      continue;  // fresh data, same policy
    }
    refused = 0;
    W = ev.weights;
    ++version;
    out.residual = ev.relative_residual;
    if (on_iteration) on_iteration(rec);
    out.history.push_back(rec);
    if (!W.allFinite()) {
      out.failed = true;
      break;
    }
    if ((settings_.relative_tolerance ? rec.relative_delta : rec.delta) < settings_.tolerance) {
      out.converged = true;
      break;
    }
  }
  out.weights = W;
  return out;
}

TrackingSummary PolicyIteration::probe(const Eigen::VectorXd& W, int starts, std::uint64_t seed) const
{
  TrackingSettings ts;
  ts.starts = starts;
  ts.seed = seed;
  ts.box = settings_.starts;
  ts.dt = settings_.dt;
  ts.v_d = settings_.v_d;
  ts.cost = settings_.cost;
  control::IrlController controller(policy(W));
  return evaluate_tracking(runner_, controller, random_starts(runner_.path(), ts), ts);
}

Eigen::VectorXd lqr_initial_weights(const control::CriticBasis& basis, double v_d, const control::CostWeights& cost)
{
  const Eigen::MatrixXd R = cost.r.asDiagonal();
  const CareSolution care = solve_care(linearised_error_A(v_d), linearised_error_B(), cost.Q, R);
  return basis.weights_from_quadratic(care.P);
}

}  // namespace curvetrack::learning
