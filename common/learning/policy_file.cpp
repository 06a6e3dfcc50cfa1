#include "learning/policy_file.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "learning/yaml_fields.hpp"

namespace curvetrack::learning {

namespace {

PolicyFile parse_node(const YAML::Node& root, const std::string& source)
{
  const YamlFields f(root, source);
  PolicyFile out;
  const std::string basis_name = f.text("basis");
  const std::vector<double> params = f.numbers("basis_params", {});
  try {
    out.policy.basis = control::make_basis(basis_name, params);
  } catch (const std::invalid_argument& e) {
    f.fail("basis", e.what());
  }
  const std::vector<double> w = f.numbers("weights");
  if (static_cast<int>(w.size()) != out.policy.basis->size())
    f.fail("weights", "basis " + basis_name + " needs " + std::to_string(out.policy.basis->size()) + " weights, got " + std::to_string(w.size()));
  out.policy.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));

  const auto Q = f.matrix("Q");
  if (Q.size() != 3 || Q[0].size() != 3 || Q[1].size() != 3 || Q[2].size() != 3) f.fail("Q", "expected a 3x3 matrix [[..],[..],[..]]");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.policy.cost.Q(i, j) = Q[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const auto R = f.matrix("R");
  if (R.size() != 2 || R[0].size() != 2 || R[1].size() != 2) f.fail("R", "expected a 2x2 matrix [[r1, 0], [0, r2]]");
  if (R[0][1] != 0.0 || R[1][0] != 0.0) f.fail("R", "must be diagonal (the tanh policy decouples the inputs)");
  out.policy.cost.r = {R[0][0], R[1][1]};
  if (const std::string why = out.policy.cost.validation_error(); !why.empty()) f.fail("Q", why);

  const YamlFields box = f.mapping("box");
  out.policy.box.v_min = box.number("v_min");
  out.policy.box.v_max = box.number("v_max");
  out.policy.box.w_max = box.number("w_max");
  box.refuse_unknown();
  if (const std::string why = out.policy.box.validation_error(); !why.empty()) f.fail("box", why);

  out.v_d = f.number("v_d");
  if (!(out.v_d > out.policy.box.v_min && out.v_d < out.policy.box.v_max))
    f.fail("v_d", "must lie strictly inside (v_min, v_max) of the box (Assumption 1)");
  out.iteration = static_cast<int>(f.integer("iteration", 0));
  if (out.iteration < 0) f.fail("iteration", "must be >= 0");
  out.converged = f.boolean("converged", false);
  out.residual = f.number("residual", 0.0);
  f.refuse_unknown();
  return out;
}

// The shortest decimal that reads back to the same double (15 digits if enough, else 17).
std::string num(double v)
{
  std::ostringstream s15;
  s15 << std::setprecision(15) << v;
  if (std::stod(s15.str()) == v) return s15.str();
  std::ostringstream s17;
  s17 << std::setprecision(17) << v;
  return s17.str();
}

std::string list(const Eigen::VectorXd& v)
{
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

}  // namespace

PolicyFile load_policy_file(const std::string& file) { return parse_node(load_yaml_file(file), file); }

PolicyFile parse_policy_yaml(const std::string& yaml_text, const std::string& source)
{
  YAML::Node n;
  try {
    n = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg);
  }
  if (!n || n.IsNull()) throw InputError(source, "", 0, "policy is empty");
  return parse_node(n, source);
}

std::string policy_to_yaml(const PolicyFile& p, const std::string& comment)
{
  p.policy.validate();
  std::ostringstream s;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) s << "# " << line << "\n";
  }
  const std::vector<double> params = p.policy.basis->params();
  s << "basis: " << p.policy.basis->name() << "\n";
  s << "basis_params: " << list(Eigen::Map<const Eigen::VectorXd>(params.data(), static_cast<Eigen::Index>(params.size()))) << "\n";
  s << "weights: " << list(p.policy.weights) << "\n";
  const Eigen::Matrix3d& Q = p.policy.cost.Q;
  s << "Q: [" << list(Q.row(0).transpose()) << ", " << list(Q.row(1).transpose()) << ", " << list(Q.row(2).transpose()) << "]\n";
  s << "R: [[" << num(p.policy.cost.r[0]) << ", 0], [0, " << num(p.policy.cost.r[1]) << "]]\n";
  s << "box: {v_min: " << num(p.policy.box.v_min) << ", v_max: " << num(p.policy.box.v_max) << ", w_max: " << num(p.policy.box.w_max) << "}\n";
  s << "v_d: " << num(p.v_d) << "\n";
  s << "iteration: " << p.iteration << "\n";
  s << "converged: " << (p.converged ? "true" : "false") << "\n";
  s << "residual: " << num(p.residual) << "\n";
  return s.str();
}

void save_policy_file(const PolicyFile& policy, const std::string& file, const std::string& comment)
{
  const std::string text = policy_to_yaml(policy, comment);
  std::ofstream out(file);
  if (!out) throw InputError(file, "", 0, "cannot write policy file");
  out << text;
  if (!out) throw InputError(file, "", 0, "error while writing policy file");
}

}  // namespace curvetrack::learning
