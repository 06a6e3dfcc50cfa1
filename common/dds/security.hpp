// DDS Security for a participant: Fast DDS' built-in plugins (PKI-DH authentication,
// Access-Permissions, AES-GCM-GMAC) configured from a keystore that
// deploy/security/make-keystore.sh made (docs/deployment.md, "DDS Security").
#pragma once

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}  // namespace eprosima::fastdds::dds

#include <string>

namespace curvetrack::dds {

// The files of one enclave (one identity) of a keystore:
//   KEYSTORE/public/identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s
//   KEYSTORE/enclaves/<enclave>/cert.pem, key.pem, permissions.p7s
struct EnclaveFiles {
  std::string enclave;  // "/uav1/controller"
  std::string identity_ca;
  std::string permissions_ca;
  std::string governance;
  std::string certificate;
  std::string private_key;
  std::string permissions;
};

// Finds the enclave's files and checks them before Fast DDS sees them, so that a bad keystore
// fails with the file it is about (Fast DDS would only refuse the participant): each file exists
// and parses; the certificate is signed by the identity CA, valid now, and the key is its key;
// governance and permissions are S/MIME documents whose signature verifies against the
// permissions CA (a document changed after signing does not). Throws InputError naming the file.
EnclaveFiles check_enclave(const std::string& keystore, const std::string& enclave);

// Turns the three plugins on in qos with the enclave's files.
void enable_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const EnclaveFiles& files);

}  // namespace curvetrack::dds
