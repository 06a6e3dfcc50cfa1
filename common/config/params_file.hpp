// ROS 2 parameter files and -p overrides, applied onto a ParameterSet.
//
//   /**:                        # every node (ROS 2 wildcard; "*" = one name token, "**" = any)
//     ros__parameters: {use_sim_time: true}
//   controller:                 # relative: node "controller" in any namespace
//     ros__parameters:
//       control_rate: 50.0
//       gains: {k_psi: 1.5}     # nested maps flatten to dotted keys: gains.k_psi
//   /uav1/controller:           # absolute: only /uav1/controller (also nestable: uav1: controller: ...)
//     ros__parameters: {...}
//
// Blocks that match the node apply in document order (later wins, as in ROS 2); blocks for other
// nodes are ignored, so one file can configure a whole launch. Unlike ROS 2, a relative node key
// matches that node name in any namespace (services run under --ns /uavN with shared files), and
// a file with no block for the node is an error (a misspelt service name would otherwise be silent).
// Scalars are typed as in ROS 2 YAML: 50 int, 50.0 double, true/yes/on bool, quoted -> string.
#pragma once

#include <string>

#include "config/parameter_set.hpp"

namespace curvetrack::config {

// Applies the blocks of the file at `path` that match `node` (a fully qualified node name such
// as "/uav1/controller"). Throws InputError naming the file, key and line for a missing file,
// malformed YAML, unknown keys, wrong types, constraint violations, or no matching block.
void apply_params_file(const std::string& path, const std::string& node, ParameterSet& params);

// The same for YAML text; `file` names it in errors.
void apply_params_yaml(const std::string& yaml, const std::string& file, const std::string& node, ParameterSet& params);

// One "-p key:=value" override (value in YAML: 50, 0.5, true, name, [a, b]). Errors name
// file "<command line>" and the key.
void apply_override(const std::string& assignment, ParameterSet& params);

// Does a params-file node key ("/**", "controller", "/uav1/controller", "/*/controller") match the
// fully qualified node name?
bool node_key_matches(const std::string& node_key, const std::string& node);

}  // namespace curvetrack::config
