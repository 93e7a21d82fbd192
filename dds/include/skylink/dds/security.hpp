// DDS Security for one participant: the six files of the OMG DDS Security 1.1 builtin plugins
// (DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC), checked before Fast DDS
// sees them, so that a missing, unreadable, expired or mismatched file is an error naming the
// file instead of a participant that fails without saying why. docs/dds.md, "Security";
// scripts/make-pki.sh makes the files.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}
namespace eprosima::fastrtps::rtps {
struct GuidPrefix_t;
}

namespace skylink::dds {

struct SecurityFiles {
  std::string identity_ca;     // PEM: the CA every participant's certificate chains to
  std::string certificate;     // PEM: this participant's identity certificate
  std::string private_key;     // PEM: its private key (unencrypted)
  std::string permissions_ca;  // PEM: the CA that signs governance and permissions
  std::string governance;      // S/MIME-signed governance document (governance.p7s)
  std::string permissions;     // S/MIME-signed permissions of this identity (permissions.p7s)
};

// The six fields by the name configurations and errors give them (SecurityFileError::field).
struct SecurityFileField {
  const char* name;
  std::string SecurityFiles::*member;
};
inline const std::array<SecurityFileField, 6> kSecurityFileFields{{
    {"identity_ca", &SecurityFiles::identity_ca},
    {"certificate", &SecurityFiles::certificate},
    {"private_key", &SecurityFiles::private_key},
    {"permissions_ca", &SecurityFiles::permissions_ca},
    {"governance", &SecurityFiles::governance},
    {"permissions", &SecurityFiles::permissions},
}};

struct SecurityConfig {
  bool enabled = false;  // false: the participant joins unprotected (a localhost run)
  SecurityFiles files;
};

// The files of `identity` in a folder laid out by scripts/make-pki.sh:
// DIR/identity_ca.pem, DIR/permissions_ca.pem, DIR/governance.p7s and
// DIR/<identity>/{cert.pem,key.pem,permissions.p7s}.
SecurityFiles security_files_in(const std::string& dir, const std::string& identity);

// One file field and what is wrong with it; `field` is the SecurityFiles member name
// ("certificate", ...), `path` the file.
struct SecurityFileError {
  std::string field;
  std::string path;
  std::string problem;
};

// What the checks learnt: the certificate's subject (RFC 2253, e.g. "CN=netsvc,O=Skylink")
// and the end of its validity.
struct SecurityIdentity {
  std::string subject;
  std::chrono::system_clock::time_point not_after;
};

class SecurityError : public std::runtime_error {
 public:
  explicit SecurityError(std::vector<SecurityFileError> errors);
  const std::vector<SecurityFileError>& errors() const { return errors_; }

 private:
  std::vector<SecurityFileError> errors_;
};

// Checks the six files, all of them, at `now`: each is set and readable; both CAs and the
// certificate parse and are valid at `now`; the certificate chains to the identity CA; the
// key is the certificate's; governance and permissions are S/MIME-signed by the permissions
// CA, and the permissions hold a grant for the certificate's subject valid at `now`.
// Throws SecurityError listing every problem found.
SecurityIdentity check_security_files(
    const SecurityFiles& files,
    std::chrono::system_clock::time_point now = std::chrono::system_clock::now());

// Sets the Fast DDS properties of the three builtin plugins on the participant QoS, with
// the files as file:// URIs (absolute paths).
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

// What `field` must be, for an error's "allowed" part: "a PEM certificate issued by the
// identity CA <identity_ca>, valid now", ...
std::string security_file_requirement(const std::string& field, const SecurityFiles& files);

// Which certificate a participant was authenticated with, from its GUID prefix. DDS Security
// 1.1 9.3.3 (and Fast DDS's PKI-DH): an authenticated participant's prefix is bit 1 followed by
// the first 47 bits of SHA-256 over its certificate's subject name (DER), and the handshake
// refuses a participant whose prefix does not match the certificate it proves it holds.
// SubjectGuidBits are those first 6 octets of the prefix for one subject.
using SubjectGuidBits = std::array<std::uint8_t, 6>;

// The bits of a subject written in RFC 2253 ("CN=agents-a,O=Skylink": the last RDN first, as
// SecurityIdentity::subject prints it). Throws std::invalid_argument when the text is not
// such a subject (escapes, multi-valued RDNs and unknown attribute types are refused).
SubjectGuidBits subject_guid_bits(const std::string& subject_rfc2253);

// True if the prefix is that of a participant authenticated with the subject of `bits`.
bool prefix_from_subject(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix,
                         const SubjectGuidBits& bits);

// "2027-12-17 21:14:48 UTC"
std::string utc_text(std::chrono::system_clock::time_point t);

// "security.certificate /etc/skylink/netsvc/cert.pem: expired on 2026-01-01 00:00:00 UTC"
std::string describe(const SecurityFileError& error);

}  // namespace skylink::dds
