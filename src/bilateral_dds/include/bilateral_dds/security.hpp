// DDS Security for a participant (OMG DDS Security 1.1 builtin plugins, as SROS2 uses them):
// PKI-DH authentication, Access-Permissions, and AES-GCM-GMAC when the governance asks for it.
// The files are an SROS2 keystore's enclave (launch_scripts/keystore.sh writes them):
//   KEYSTORE/enclaves/<enclave>/{cert.pem, key.pem, identity_ca.cert.pem,
//                                 permissions_ca.cert.pem, governance.p7s, permissions.p7s}
// (and governance_encrypted.p7s for payload encryption). Before a participant is created its
// own files are checked (present, certificate issued by the identity CA and valid now, the
// governance and the permissions signed by the permissions CA, the permissions granted to this
// certificate's subject): Fast DDS itself only reports "initialization error".
#pragma once
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace bilateral::dds {

struct SecurityOptions {
  std::string keystore;  // "" = not secured (unless ROS_SECURITY_ENABLE=true names one)
  std::string enclave;   // "/setpoint_selector"; "" = "/" + the participant's name
  bool encrypt = false;  // governance_encrypted.p7s: payloads (and metadata) encrypted
};

/// The security a participant runs with: the options, else ROS 2's environment
/// (ROS_SECURITY_ENABLE=true with ROS_SECURITY_KEYSTORE, ROS_SECURITY_ENCLAVE_OVERRIDE,
/// ROS_SECURITY_STRATEGY=Enforce|Permissive). enabled false: unsecured.
struct ResolvedSecurity {
  bool enabled = false;
  bool permissive = false;  // ROS_SECURITY_STRATEGY=Permissive: unsecured when the files are missing
  std::string enclave;      // "/setpoint_selector"
  std::string dir;          // KEYSTORE/enclaves/setpoint_selector
  bool encrypt = false;
};
ResolvedSecurity resolve_security(const SecurityOptions& o, const std::string& participant_name);

/// "" when the enclave's files are complete, signed by their CAs, valid now and granted to the
/// certificate's subject; else the first problem, naming the file and why.
std::string verify_enclave(const ResolvedSecurity& s);

/// The participant properties of the builtin plugins for the enclave's files.
void apply_security(const ResolvedSecurity& s, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace bilateral::dds
