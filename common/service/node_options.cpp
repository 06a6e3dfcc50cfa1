#include "service/node_options.hpp"

namespace curvetrack::service {

dds::NodeOptions node_options(const config::Parameters& args)
{
  dds::NodeOptions options;
  options.name = args.name;
  options.ns = args.ns;
  options.profile_file = args.dds_profile;
  options.security_keystore = args.security_keystore;
  options.security_enclave = args.security_enclave;
  return options;
}

}  // namespace curvetrack::service
