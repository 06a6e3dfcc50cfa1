#include "service/run_service.hpp"

#include <exception>

#include "core/input_error.hpp"
#include "service/crash_report.hpp"
#include "service/log.hpp"

namespace curvetrack::service {

int run_service(const char* argv0, const std::function<int()>& body)
{
  install_crash_report(argv0);
  try {
    log::init(argv0);
    return body();
  } catch (const InputError& e) {
    log::error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    log::error(e.what());
    return kExitFailure;
  }
}

}  // namespace curvetrack::service
