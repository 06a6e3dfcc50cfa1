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
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.line + 1, std::string("damaged checkpoint: ") + e.msg);
  }
  return c;
}

}  // namespace curvetrack::learner
