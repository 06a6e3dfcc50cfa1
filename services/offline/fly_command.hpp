// curvetrack-offline fly: one flight of the services' loop in one process (flight_loop.hpp).
#pragma once

#include <iosfwd>

#include "offline/flight_loop.hpp"
#include "offline_commands.hpp"

namespace curvetrack::offline {

// The flight an option set describes (--path, --controller, --policy, --sim-params,
// --controller-params, --box, --vd, --wind, --gusts, --seed, --duration, --start, --state, --model).
FlightSpec flight_spec_from(const Options& options);
int run_fly(const Options& options, std::ostream& out);
extern const char* const kFlyOptions[];

}  // namespace curvetrack::offline
