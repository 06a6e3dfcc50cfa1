// Which Fast DDS XML profile a process uses. Loaded once per process and applied through the
// factory's default participant QoS — a locally built DomainParticipantQos would ignore it.
#pragma once

#include <string>

namespace curvetrack::dds {

// Order of precedence:
//  1. an explicit file (--dds-profile FILE / dds_profile parameter);
//  2. the FASTRTPS_DEFAULT_PROFILES_FILE environment variable (Fast DDS' own mechanism);
//  3. the built-in localhost profile (deploy/profiles/localhost.xml, embedded at build time),
//     so that no discovery traffic leaves the machine unless a user asks for it.
// Throws curvetrack::InputError naming the file if it is missing or not a valid profile.
// Returns a description of what was loaded, e.g. "deploy/profiles/udp.xml".
std::string load_profile(const std::string& explicit_file);

// The embedded text of deploy/profiles/localhost.xml.
const char* builtin_localhost_profile();

}  // namespace curvetrack::dds
