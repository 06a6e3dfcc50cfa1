#include "learner/learner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "learning/policy_evaluation.hpp"
#include "learning/policy_iteration.hpp"
#include "time/time_point.hpp"

namespace curvetrack::learner {

PolicyLearner::PolicyLearner(LearnerParams params)
    : params_(std::move(params)),
      basis_(control::make_basis(params_.basis, params_.basis_params)),
      batch_(static_cast<std::size_t>(params_.batch_size))
{
  cost_.Q = Eigen::Vector3d(params_.q_diag[0], params_.q_diag[1], params_.q_diag[2]).asDiagonal();
  cost_.r = Eigen::Vector2d(params_.r_diag[0], params_.r_diag[1]);
  if (params_.safeguarded) safeguard_.emplace(params_.safeguard);
}

void PolicyLearner::start(double v_d, const InputBox& box, const std::optional<Checkpoint>& resume,
                          const std::optional<learning::PolicyFile>& initial)
{
  if (started_) return;
  v_d_ = v_d;
  box_ = box;
  if (resume) {
    if (resume->basis != basis_->name() || resume->weights.size() != basis_->size())
      throw std::invalid_argument("checkpoint basis " + resume->basis + " (" + std::to_string(resume->weights.size()) +
                                  " weights) does not match the learner's basis " + basis_->name());
    W_ = resume->weights;
    iteration_ = resume->iteration;
    version_ = resume->version;
    converged_ = resume->converged;
    last_delta_ = resume->delta;
    last_residual_ = resume->residual;
    delta_history_ = resume->delta_history;
    if (safeguard_ && resume->safeguard) {
      if (resume->safeguard->incumbent.size() != basis_->size())
        throw std::invalid_argument("checkpoint safeguard state does not match the learner's basis " + basis_->name());
      safeguard_->restore(*resume->safeguard);
    }
  } else if (initial) {
    if (initial->policy.basis->name() != basis_->name() || initial->policy.weights.size() != basis_->size())
      throw std::invalid_argument("initial policy basis " + initial->policy.basis->name() + " does not match the learner's basis " +
                                  basis_->name());
    W_ = initial->policy.weights;
    version_ = 1;
  } else {
    W_ = learning::lqr_initial_weights(*basis_, v_d_, cost_);
    version_ = 1;
  }
  batch_.set_version(version_);
  started_ = true;
}

bool PolicyLearner::add_sample(const FlightSample& m)
{
  ++received_;
  auto drop = [this] {
    ++dropped_;
    return false;
  };
  if (!started_ || done()) return drop();
  const learning::IrlSample& s = m.irl;
  if (!(s.interval > 0.0)) return drop();
  if (params_.fixed_starts) {
    // A version learns only from episodes begun under it: the tail of an episode that an earlier
    // version started, flown after the switch, would make the batch depend on when the switch
    // landed. Decided from the samples alone, so a replay decides the same.
    if (s.policy_version != version_) {
      last_foreign_episode_ = std::max(last_foreign_episode_, m.episode);
      return drop();
    }
    if (m.episode <= last_foreign_episode_ || m.episode < first_episode_) return drop();
  }
  const double cut = params_.cut_radius;  // the compact set of the paper: data outside is cut off
  const bool outside =
      std::abs(s.e_start.x()) > cut || std::abs(s.e_start.y()) > cut || std::abs(s.e_end.x()) > cut || std::abs(s.e_end.y()) > cut;
  if (params_.fixed_starts && m.episode != 0) {
    // Only the episode's window (episode_duration from its first sample, until a cut) is learnt
    // from, as the episode scheduler ends it: what the vehicle flies until the next reset lands
    // depends on timing.
    const double end = m.end_seconds();
    auto [it, fresh] = episode_windows_.try_emplace(m.episode, EpisodeWindow{m.start_seconds(), false});
    if (fresh) episode_windows_.erase(episode_windows_.begin(), episode_windows_.lower_bound(last_foreign_episode_));
    EpisodeWindow& w = it->second;
    if (w.closed || end - w.start > params_.episode_duration + 1e-6) return drop();
    if (outside) w.closed = true;
  }
  if (outside) return drop();
  if (!batch_.add(s)) return drop();
  return true;
}

UpdateOutcome PolicyLearner::update()
{
  UpdateOutcome out;
  const std::vector<learning::IrlSample> batch = batch_.take();
  out.samples = batch.size();
  learning::EvaluationResult r = params_.rule == learning::UpdateRule::gradient
                                     ? learning::evaluate_gradient(*basis_, W_, batch, params_.gradient)
                                     : learning::evaluate_least_squares(*basis_, W_, batch, params_.least_squares);
  out.condition = r.condition;
  out.residual = r.relative_residual;
  last_condition_ = r.condition;
  last_batch_ = batch.size();
  bool finite = r.accepted && r.weights.size() == W_.size() && r.weights.allFinite();
  if (!finite) {
    out.accepted = false;
    out.reason = r.accepted ? "non-finite weights" : r.reason;
    if (++refused_in_row_ >= params_.max_refused) failed_ = true;
    batch_.set_version(version_);  // collect a fresh batch of the same policy
    return out;
  }
  refused_in_row_ = 0;
  out.accepted = true;
  Eigen::VectorXd next = r.weights;
  if (safeguard_) {
    out.score = learning::score_batch(batch, params_.safeguard.region);
    const learning::SafeguardedImprovement::Decision d = safeguard_->offer(W_, out.score, r.weights);
    out.verdict = d.verdict;
    out.step = d.step;
    out.reason = d.reason;
    next = d.next;
    // The last version of a run is the best verified one, not an untried candidate.
    if (iteration_ + 1 >= params_.max_iterations) next = safeguard_->incumbent();
  }
  out.delta = (next - W_).norm();
  // Safeguarded: converged once no verified improvement is left (the incumbent is final).
  if (safeguard_)
    converged_ = out.verdict == learning::SafeguardVerdict::kFinished;
  else
    converged_ = params_.relative_tolerance ? out.delta < params_.tolerance * std::max(r.weights.norm(), 1e-300)
                                            : learning::weights_converged(W_, r.weights, params_.tolerance);
  W_ = next;
  ++iteration_;
  ++version_;
  last_delta_ = out.delta;
  last_residual_ = r.relative_residual;
  delta_history_.push_back(out.delta);
  batch_.set_version(version_);
  return out;
}

curvetrack_msgs::msg::Policy PolicyLearner::policy_message() const
{
  curvetrack_msgs::msg::Policy p;
  p.version(version_);
  p.basis(basis_->name());
  p.basis_params(basis_->params());
  p.weights(std::vector<double>(W_.data(), W_.data() + W_.size()));
  std::array<double, 9> q{};
  for (int i = 0; i < 9; ++i) q[i] = cost_.Q(i / 3, i % 3);
  p.q(q);
  p.r(std::array<double, 4>{cost_.r[0], 0.0, 0.0, cost_.r[1]});
  p.iteration(static_cast<std::uint32_t>(iteration_));
  p.residual(last_residual_);
  p.converged(converged_);
  return p;
}

Checkpoint PolicyLearner::checkpoint(std::uint32_t next_episode) const
{
  Checkpoint c;
  c.iteration = iteration_;
  c.version = version_;
  c.basis = basis_->name();
  c.basis_params = basis_->params();
  c.weights = W_;
  c.converged = converged_;
  c.delta = last_delta_;
  c.residual = last_residual_;
  c.next_episode = next_episode;
  c.v_d = v_d_;
  c.box = box_;
  c.delta_history = delta_history_;
  if (safeguard_) c.safeguard = safeguard_->state();
  return c;
}

learning::PolicyFile PolicyLearner::policy_file() const
{
  learning::PolicyFile f;
  f.policy.basis = basis_;
  // Safeguarded: the best verified policy (a candidate in flight is not yet known to be better).
  f.policy.weights = safeguard_ && safeguard_->has_incumbent() ? safeguard_->incumbent() : W_;
  f.policy.cost = cost_;
  f.policy.box = box_;
  f.v_d = v_d_;
  f.iteration = iteration_;
  f.converged = converged_;
  f.residual = last_residual_;
  return f;
}

curvetrack_msgs::msg::LearnerStatus PolicyLearner::status(const std::string& phase, double eta) const
{
  curvetrack_msgs::msg::LearnerStatus s;
  s.phase(phase);
  s.iteration(static_cast<std::uint32_t>(iteration_));
  s.policy_version(version_);
  s.delta_w(last_delta_);
  s.batch_size(static_cast<std::uint32_t>(last_batch_));
  s.samples_received(received_);
  s.samples_dropped(dropped_);
  s.condition_number(params_.rule == learning::UpdateRule::least_squares ? last_condition_ : 0.0);
  s.eta(eta);
  return s;
}

}  // namespace curvetrack::learner
