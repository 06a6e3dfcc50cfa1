// The end of an executable's main(): runs the body (create the node, run the service, or a tool's
// work) and turns what escapes it into the process's exit code, the same way for every program
// (the policy of service/log.hpp: 0 success, 1 runtime failure, 2 bad input).
#pragma once

#include <functional>

namespace curvetrack::service {

// First installs the crash report (service/crash_report.hpp), names the logger after argv0 and reads its level
// (log::init). Returns the body's value; an InputError (bad input found once running, e.g. a mission file, or a bad
// CURVETRACK_LOG_LEVEL): "<program>: error: ..." on stderr and exit code 2; any other exception
// (Fast DDS refused an entity, a file could not be written): "<program>: error: ..." and exit
// code 1. A tool that maps more of its own errors to 2 catches them in its body.
int run_service(const char* argv0, const std::function<int()>& body);

}  // namespace curvetrack::service
