#include "service/run_service.hpp"

#include <filesystem>
#include <iostream>
#include <string>

#include "core/input_error.hpp"

namespace curvetrack::service {

int run_service(const char* argv0, const std::function<int()>& body)
{
  const std::string program = std::filesystem::path(argv0 ? argv0 : "").filename().string();
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    return InputError::kExitCode;
  } catch (const std::exception& e) {
    std::cerr << program << ": fatal: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace curvetrack::service
