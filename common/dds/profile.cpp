#include "dds/profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include "core/input_error.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;

std::string load_profile(const std::string& explicit_file)
{
  static std::mutex mutex;
  static std::string loaded;  // what this process loaded; one profile per process
  std::lock_guard<std::mutex> lock(mutex);
  if (!loaded.empty()) return loaded;

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  std::string file = explicit_file;
  if (file.empty() && env && *env) file = env;

  if (!file.empty()) {
    if (!std::ifstream(file).good())
      throw InputError(file, "dds_profile", 0, "Fast DDS profile file not found or not readable");
    // load_profiles() reads FASTRTPS_DEFAULT_PROFILES_FILE itself; an explicit file comes after.
    factory->load_profiles();
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
      throw InputError(file, "dds_profile", 0, "not a valid Fast DDS XML profile file (see the Fast DDS log above)");
    loaded = file;
  } else {
    const char* xml = builtin_localhost_profile();
    if (factory->load_XML_profiles_string(xml, std::strlen(xml)) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("the built-in localhost Fast DDS profile failed to load");
    loaded = "builtin:localhost";
  }
  return loaded;
}

}  // namespace curvetrack::dds
