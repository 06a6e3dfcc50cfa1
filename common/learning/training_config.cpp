#include "learning/training_config.hpp"

#include <filesystem>

#include "learning/yaml_fields.hpp"

namespace curvetrack::learning {

namespace {

std::string resolve(const std::string& relative_to_file, const std::string& p)
{
  const std::filesystem::path path(p);
  if (path.is_absolute()) return p;
  return (std::filesystem::path(relative_to_file).parent_path() / path).lexically_normal().string();
}

void read_matrix3(const YamlFields& f, const std::string& key, Eigen::Matrix3d& Q)
{
  const auto m = f.matrix(key);
  if (m.size() != 3 || m[0].size() != 3 || m[1].size() != 3 || m[2].size() != 3) f.fail(key, "expected a 3x3 matrix");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
}

}  // namespace

TrainingConfig load_training_config(const std::string& file)
{
  const YamlFields f(load_yaml_file(file), file);
  TrainingConfig c;
  c.source = file;
  c.path_file = resolve(file, f.text("path"));
  c.output_file = f.has("output") ? resolve(file, f.text("output")) : "";
  const std::string basis = f.text("basis");
  try {
    c.basis = control::make_basis(basis, f.numbers("basis_params", {}));
  } catch (const std::invalid_argument& e) {
    f.fail("basis", e.what());
  }
  if (f.has("initial")) {
    const YAML::Node init = f.get("initial");
    if (init.IsScalar() && init.Scalar() == "lqr") {
      c.initial_lqr = true;
    } else if (init.IsSequence()) {
      const std::vector<double> w = f.numbers("initial");
      if (static_cast<int>(w.size()) != c.basis->size())
        f.fail("initial", "basis " + basis + " needs " + std::to_string(c.basis->size()) + " weights, got " + std::to_string(w.size()));
      c.initial_lqr = false;
      c.initial_weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
    } else {
      f.fail("initial", "expected 'lqr' or a list of weights");
    }
  }
  PolicyIterationSettings& s = c.settings;
  try {
    s.rule = parse_update_rule(f.text("rule", "least_squares"));
  } catch (const std::invalid_argument& e) {
    f.fail("rule", e.what());
  }
  s.gradient.alpha = f.number("alpha", s.gradient.alpha);
  if (!(s.gradient.alpha > 0.0)) f.fail("alpha", "must be > 0");
  s.gradient.passes = static_cast<int>(f.integer("passes", s.gradient.passes));
  if (s.gradient.passes < 1) f.fail("passes", "must be >= 1");
  s.least_squares.max_condition = f.number("max_condition", s.least_squares.max_condition);
  if (!(s.least_squares.max_condition > 1.0)) f.fail("max_condition", "must be > 1");
  s.least_squares.ridge = f.number("ridge", s.least_squares.ridge);
  if (!(s.least_squares.ridge >= 0.0)) f.fail("ridge", "must be >= 0");
  s.least_squares.rho_scale = f.number("rho_scale", s.least_squares.rho_scale);
  if (!(s.least_squares.rho_scale >= 0.0)) f.fail("rho_scale", "must be >= 0 (0 = unweighted)");
  s.batch_size = static_cast<int>(f.integer("batch_size", s.batch_size));
  if (s.batch_size < 1) f.fail("batch_size", "must be >= 1");
  s.dt = f.number("dt", s.dt);
  if (!(s.dt > 0.0)) f.fail("dt", "must be > 0");
  s.interval = f.number("interval", s.interval);
  if (!(s.interval > 0.0)) f.fail("interval", "must be > 0");
  if (std::abs(s.interval / s.dt - std::round(s.interval / s.dt)) > 1e-6) f.fail("interval", "must be a multiple of dt");
  s.sample_spacing = f.number("sample_spacing", s.sample_spacing);
  if (!(s.sample_spacing >= 0.0)) f.fail("sample_spacing", "must be >= 0");
  s.episode_duration = f.number("episode_duration", s.episode_duration);
  if (!(s.episode_duration > s.interval)) f.fail("episode_duration", "must exceed the interval");
  s.cut_radius = f.number("cut_radius", s.cut_radius);
  if (!(s.cut_radius > 0.0)) f.fail("cut_radius", "must be > 0");
  if (f.has("starts")) {
    const YamlFields st = f.mapping("starts");
    s.starts.x_e = st.number("x_e", s.starts.x_e);
    s.starts.y_e = st.number("y_e", s.starts.y_e);
    s.starts.psi_e = st.number("psi_e", s.starts.psi_e);
    st.refuse_unknown();
    try {
      s.starts.validate();
    } catch (const std::invalid_argument& e) {
      f.fail("starts", e.what());
    }
  }
  s.max_iterations = static_cast<int>(f.integer("max_iterations", s.max_iterations));
  if (s.max_iterations < 1) f.fail("max_iterations", "must be >= 1");
  s.tolerance = f.number("tolerance", s.tolerance);
  if (!(s.tolerance > 0.0)) f.fail("tolerance", "must be > 0");
  s.relative_tolerance = f.boolean("relative_tolerance", s.relative_tolerance);
  s.fixed_starts = f.boolean("fixed_starts", s.fixed_starts);
  s.max_refused = static_cast<int>(f.integer("max_refused", s.max_refused));
  if (s.max_refused < 1) f.fail("max_refused", "must be >= 1");
  const long seed = f.integer("seed", 1);
  if (seed < 0) f.fail("seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  c.v_d_given = f.has("v_d");
  if (c.v_d_given) c.v_d_line = f.line_of("v_d");
  s.v_d = f.number("v_d", s.v_d);
  if (!(s.v_d > 0.0)) f.fail("v_d", "must be > 0");
  if (f.has("box")) {
    const YamlFields b = f.mapping("box");
    s.box.v_min = b.number("v_min");
    s.box.v_max = b.number("v_max");
    s.box.w_max = b.number("w_max");
    b.refuse_unknown();
    if (const std::string why = s.box.validation_error(); !why.empty()) f.fail("box", why);
  }
  if (f.has("Q")) read_matrix3(f, "Q", s.cost.Q);
  if (f.has("R")) {
    const auto R = f.matrix("R");
    if (R.size() != 2 || R[0].size() != 2 || R[1].size() != 2 || R[0][1] != 0.0 || R[1][0] != 0.0) f.fail("R", "expected a diagonal 2x2 matrix");
    s.cost.r = {R[0][0], R[1][1]};
  }
  if (const std::string why = s.cost.validation_error(); !why.empty()) f.fail("Q", why);
  c.probe_starts = static_cast<int>(f.integer("probe_starts", c.probe_starts));
  if (c.probe_starts < 0) f.fail("probe_starts", "must be >= 0");
  f.refuse_unknown();
  return c;
}

}  // namespace curvetrack::learning
