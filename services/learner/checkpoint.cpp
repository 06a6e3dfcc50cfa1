#include "learner/checkpoint.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/input_error.hpp"

namespace curvetrack::learner {

void write_file_atomically(const std::string& file, const std::string& text)
{
  const std::filesystem::path target(file);
  if (target.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
  }
  const std::string temp = file + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError(file, "", 0, "cannot write " + temp);
    }
  }
  if (std::rename(temp.c_str(), file.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError(file, "", 0, "cannot rename " + temp + " to " + file);
  }
}

void save_checkpoint(const Checkpoint& c, const std::string& file)
{
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "iteration" << YAML::Value << c.iteration;
  y << YAML::Key << "version" << YAML::Value << c.version;
  y << YAML::Key << "basis" << YAML::Value << c.basis;
  y << YAML::Key << "basis_params" << YAML::Value << YAML::Flow << c.basis_params;
  std::vector<double> w(c.weights.data(), c.weights.data() + c.weights.size());
  y << YAML::Key << "weights" << YAML::Value << YAML::Flow << w;
  y << YAML::Key << "converged" << YAML::Value << c.converged;
  y << YAML::Key << "delta" << YAML::Value << c.delta;
  y << YAML::Key << "residual" << YAML::Value << c.residual;
  y << YAML::Key << "next_episode" << YAML::Value << c.next_episode;
  y << YAML::Key << "v_d" << YAML::Value << c.v_d;
  y << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "v_min" << YAML::Value << c.box.v_min
    << YAML::Key << "v_max" << YAML::Value << c.box.v_max << YAML::Key << "w_max" << YAML::Value << c.box.w_max << YAML::EndMap;
  y << YAML::Key << "delta_history" << YAML::Value << YAML::Flow << c.delta_history;
  if (c.safeguard) {
    const auto& g = *c.safeguard;
    auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    y << YAML::Key << "safeguard" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "incumbent" << YAML::Value << YAML::Flow << vec(g.incumbent);
    y << YAML::Key << "incumbent_fit" << YAML::Value << YAML::Flow << vec(g.incumbent_fit);
    y << YAML::Key << "samples" << YAML::Value << g.score.samples;
    y << YAML::Key << "cost" << YAML::Value << g.score.cost;
    y << YAML::Key << "tracking_samples" << YAML::Value << g.score.tracking_samples;
    y << YAML::Key << "tracking_rate" << YAML::Value << g.score.tracking_rate;
    y << YAML::Key << "step" << YAML::Value << g.step;
    y << YAML::Key << "accepted" << YAML::Value << g.accepted;
    y << YAML::Key << "refused" << YAML::Value << g.refused;
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  write_file_atomically(file, std::string("# curvetrack-learner checkpoint\n") + y.c_str() + "\n");
}

std::optional<Checkpoint> load_checkpoint(const std::string& file)
{
  if (!std::filesystem::exists(file)) return std::nullopt;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.line + 1, std::string("not YAML: ") + e.msg);
  }
  auto need = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n) throw InputError(file, key, 0, "missing");
    return n;
  };
  Checkpoint c;
  try {
    c.iteration = need("iteration").as<int>();
    c.version = need("version").as<std::uint32_t>();
    c.basis = need("basis").as<std::string>();
    c.basis_params = need("basis_params").as<std::vector<double>>();
    const auto w = need("weights").as<std::vector<double>>();
    c.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
    for (double v : w)
      if (!std::isfinite(v)) throw InputError(file, "weights", need("weights").Mark().line + 1, "non-finite weight");
    c.converged = need("converged").as<bool>();
    c.delta = need("delta").as<double>();
    c.residual = need("residual").as<double>();
    c.next_episode = need("next_episode").as<std::uint32_t>();
    c.v_d = need("v_d").as<double>();
    const YAML::Node box = need("box");
    c.box = InputBox{box["v_min"].as<double>(), box["v_max"].as<double>(), box["w_max"].as<double>()};
    if (root["delta_history"]) c.delta_history = root["delta_history"].as<std::vector<double>>();
    if (const YAML::Node g = root["safeguard"]) {
      auto vec = [&](const char* key) {
        const auto v = g[key].as<std::vector<double>>();
        for (double x : v)
          if (!std::isfinite(x))
            throw InputError(file, std::string("safeguard.") + key, g[key].Mark().line + 1, "non-finite weight");
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
      };
      learning::SafeguardedImprovement::State s;
      s.incumbent = vec("incumbent");
      s.incumbent_fit = vec("incumbent_fit");
      if (s.incumbent.size() != s.incumbent_fit.size())
        throw InputError(file, "safeguard.incumbent_fit", g["incumbent_fit"].Mark().line + 1,
                         "size differs from safeguard.incumbent");
      s.score.samples = g["samples"].as<std::size_t>();
      s.score.cost = g["cost"].as<double>();
      s.score.tracking_samples = g["tracking_samples"].as<std::size_t>();
      s.score.tracking_rate = g["tracking_rate"].as<double>();
      s.step = g["step"].as<double>();
      s.accepted = g["accepted"].as<int>();
      s.refused = g["refused"].as<int>();
      c.safeguard = s;
    }
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.line + 1, std::string("damaged checkpoint: ") + e.msg);
  }
  return c;
}

}  // namespace curvetrack::learner
