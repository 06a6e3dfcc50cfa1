// Controllers by name, for tools and services that pick one from a command line or a config.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/baselines.hpp"
#include "control/irl_controller.hpp"

namespace curvetrack::control {

// "plos", "nlgl" or "bs" with their documented default gains; throws std::invalid_argument otherwise.
std::unique_ptr<Controller> make_baseline(const std::string& kind, const InputBox& box);

// "irl", "plos", "nlgl", "bs".
std::vector<std::string> controller_kinds();

}  // namespace curvetrack::control
