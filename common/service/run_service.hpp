// The end of a service's main(): runs the body (create the node, run the service) and turns what
// escapes it into the process's exit code, the same way for every service.
#pragma once

#include <functional>

namespace curvetrack::service {

// The body's return value; an InputError (bad input found once running, e.g. a mission file):
// "<program>: error: ..." on stderr and exit code 2; any other exception (Fast DDS refused an
// entity, a file could not be written): "<program>: fatal: ..." and exit code 1.
int run_service(const char* argv0, const std::function<int()>& body);

}  // namespace curvetrack::service
