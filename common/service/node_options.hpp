// The DDS node options a service was started with (--ns, --name, --dds-profile, --security, --enclave).
#pragma once

#include "config/command_line.hpp"
#include "dds/node.hpp"

namespace curvetrack::service {

dds::NodeOptions node_options(const config::Parameters& args);

}  // namespace curvetrack::service
