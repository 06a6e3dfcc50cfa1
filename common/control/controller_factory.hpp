// Controllers by kind, for tools and services that pick one from a command line or a config: the
// one list of kinds (parsed once, compared as an enum everywhere else).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/baselines.hpp"
#include "control/irl_controller.hpp"

namespace curvetrack::control {

// "irl" | "plos" | "nlgl" | "bs" | "npfg"; throws std::invalid_argument naming the known kinds.
ControllerKind parse_controller_kind(const std::string& name);
const char* to_string(ControllerKind kind);
// Every kind's name, the learned policy first.
std::vector<std::string> controller_kinds();
// The baselines' names (every kind but irl).
std::vector<std::string> baseline_kinds();

// A baseline with its documented default gains; throws std::invalid_argument for kIrl (a learned
// policy needs weights: IrlController).
std::unique_ptr<Controller> make_baseline(ControllerKind kind, const InputBox& box);
std::unique_ptr<Controller> make_baseline(const std::string& kind, const InputBox& box);

}  // namespace curvetrack::control
