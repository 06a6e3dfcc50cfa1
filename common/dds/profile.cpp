#include "dds/profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>

#include "core/input_error.hpp"

namespace curvetrack::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Fast DDS 2.9 computes the factory's default participant QoS once, in load_profiles(), from the
// XML loaded by then; load_XML_profiles_file()/_string() do not update it. Without this, every
// participant silently used Fast DDS' built-in transports (shared memory plus UDP on every
// interface, multicast discovery) whatever profile was asked for.
void apply_default_profile(fdds::DomainParticipantFactory* factory, const std::string& source)
{
  factory->set_default_participant_qos(fdds::PARTICIPANT_QOS_DEFAULT);  // re-read the default XML profile
  if (factory->get_default_participant_qos() == fdds::PARTICIPANT_QOS_DEFAULT)
    throw InputError(
        source, "dds_profile", 0,
        "no participant profile with is_default_profile=\"true\" (Fast DDS would use its built-in transports)");
}

}  // namespace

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

  // Fast DDS' own start-up loading (FASTRTPS_DEFAULT_PROFILES_FILE, DEFAULT_FASTRTPS_PROFILES.xml in
  // the working directory) happens first, so the profile chosen here is the last word.
  factory->load_profiles();
  if (!file.empty()) {
    if (!std::ifstream(file).good())
      throw InputError(file, "dds_profile", 0, "Fast DDS profile file not found or not readable");
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
      throw InputError(file, "dds_profile", 0, "not a valid Fast DDS XML profile file (see the Fast DDS log above)");
    apply_default_profile(factory, file);
    loaded = file;
  } else {
    const char* xml = builtin_localhost_profile();
    if (factory->load_XML_profiles_string(xml, std::strlen(xml)) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("the built-in localhost Fast DDS profile failed to load");
    apply_default_profile(factory, "builtin:localhost");
    loaded = "builtin:localhost";
  }
  return loaded;
}

}  // namespace curvetrack::dds
