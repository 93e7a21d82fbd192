#include "skylink/dds/security.hpp"

#include <fmt/format.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <ctime>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

namespace skylink::dds {

namespace {

using Clock = std::chrono::system_clock;

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;

// The oldest OpenSSL error of this thread, and the queue emptied.
std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "no detail from OpenSSL";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

BioPtr memory_bio(const std::string& bytes) {
  return BioPtr(BIO_new_mem_buf(bytes.data(), static_cast<int>(bytes.size())));
}

std::string asn1_utc_text(const ASN1_TIME* time) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(time, &tm) != 1) return "(unreadable time)";
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

Clock::time_point to_time_point(const ASN1_TIME* time) {
  std::tm tm{};
  ASN1_TIME_to_tm(time, &tm);
  return Clock::from_time_t(timegm(&tm));
}

// The RFC 2253 text of a name, e.g. "CN=netsvc,O=Skylink".
std::string rfc2253(const X509_NAME* name) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), name, 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// A distinguished name as the set of its "type=value" parts, so that two spellings in a
// different order compare equal (a grant's subject_name against the certificate's subject).
std::set<std::string> name_parts(const std::string& name) {
  std::set<std::string> parts;
  std::istringstream in(name);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto first = part.find_first_not_of(" \t\r\n");
    const auto last = part.find_last_not_of(" \t\r\n");
    if (first != std::string::npos) parts.insert(part.substr(first, last - first + 1));
  }
  return parts;
}

// The files are read once, the problems collected; each check reports against its field.
class FileChecks {
 public:
  explicit FileChecks(Clock::time_point now) : now_(now), now_t_(Clock::to_time_t(now)) {}

  void problem(const std::string& field, const std::string& path, std::string what) {
    errors_.push_back({field, path, std::move(what)});
  }
  const std::vector<SecurityFileError>& errors() const { return errors_; }

  std::optional<std::string> read(const std::string& field, const std::string& path) {
    if (path.empty()) {
      problem(field, path, "not set (every file is needed when security is enabled)");
      return std::nullopt;
    }
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
      problem(field, path, "no such file");
      return std::nullopt;
    }
    if (!std::filesystem::is_regular_file(status)) {
      problem(field, path, "not a regular file");
      return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    if (!(in && bytes << in.rdbuf())) {
      problem(field, path, "cannot be read");
      return std::nullopt;
    }
    return bytes.str();
  }

  X509Ptr certificate(const std::string& field, const std::string& path) {
    const auto bytes = read(field, path);
    if (!bytes) return nullptr;
    X509Ptr cert(PEM_read_bio_X509(memory_bio(*bytes).get(), nullptr, nullptr, nullptr));
    if (!cert) {
      problem(field, path, "not a PEM certificate (" + openssl_error() + ")");
      return nullptr;
    }
    if (X509_cmp_time(X509_get0_notAfter(cert.get()), &now_t_) < 0) {
      problem(field, path, "expired on " + asn1_utc_text(X509_get0_notAfter(cert.get())));
    } else if (X509_cmp_time(X509_get0_notBefore(cert.get()), &now_t_) > 0) {
      problem(field, path, "not valid before " + asn1_utc_text(X509_get0_notBefore(cert.get())));
    }
    return cert;
  }

  KeyPtr private_key(const std::string& field, const std::string& path) {
    const auto bytes = read(field, path);
    if (!bytes) return nullptr;
    // No passphrase callback: an encrypted key is refused instead of prompting.
    const auto no_passphrase = [](char*, int, int, void*) { return 0; };
    KeyPtr key(PEM_read_bio_PrivateKey(memory_bio(*bytes).get(), nullptr, no_passphrase, nullptr));
    if (!key) problem(field, path, "not an unencrypted PEM private key (" + openssl_error() + ")");
    return key;
  }

  // The signed content of an S/MIME document, verified against the CA; nullopt on failure.
  std::optional<std::string> signed_text(const std::string& field, const std::string& path,
                                         X509* ca, const std::string& ca_path) {
    const auto bytes = read(field, path);
    if (!bytes) return std::nullopt;
    BIO* content_raw = nullptr;
    Pkcs7Ptr p7(SMIME_read_PKCS7(memory_bio(*bytes).get(), &content_raw));
    BioPtr content(content_raw);
    if (!p7) {
      problem(field, path, "not an S/MIME signed document (" + openssl_error() + ")");
      return std::nullopt;
    }
    if (ca == nullptr) return std::nullopt;  // the CA's own problem is reported already
    StorePtr store(X509_STORE_new());
    X509_STORE_add_cert(store.get(), ca);
    X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
    X509_STORE_set_flags(store.get(), X509_V_FLAG_NO_CHECK_TIME);
    BioPtr out(BIO_new(BIO_s_mem()));
    if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
      problem(field, path,
              "its signature does not verify against the permissions CA " + ca_path + " (" +
                  openssl_error() + ")");
      return std::nullopt;
    }
    char* data = nullptr;
    const long size = BIO_get_mem_data(out.get(), &data);
    return std::string(data, static_cast<std::size_t>(size));
  }

  void chains_to(const std::string& field, const std::string& path, X509* cert, X509* ca,
                 const std::string& ca_path) {
    StorePtr store(X509_STORE_new());
    X509_STORE_add_cert(store.get(), ca);
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
    // Validity is checked on its own above; here only the chain of signatures.
    X509_STORE_CTX_set_flags(ctx.get(), X509_V_FLAG_NO_CHECK_TIME);
    if (X509_verify_cert(ctx.get()) != 1) {
      problem(field, path,
              "not issued by the identity CA " + ca_path + " (" +
                  X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")");
    }
    ERR_clear_error();
  }

  void grant_for(const std::string& path, const std::string& xml, const std::string& subject) {
    const std::set<std::string> wanted = name_parts(subject);
    std::vector<std::string> subjects;
    for (std::size_t at = xml.find("<grant"); at != std::string::npos;
         at = xml.find("<grant", at + 1)) {
      const std::size_t end = xml.find("</grant>", at);
      const std::string grant = xml.substr(at, end == std::string::npos ? end : end - at);
      const std::string name = element(grant, "subject_name");
      subjects.push_back(name);
      if (name_parts(name) != wanted) continue;
      const auto not_before = grant_time(element(grant, "not_before"));
      const auto not_after = grant_time(element(grant, "not_after"));
      if (!not_before || !not_after) {
        problem("permissions", path, "the grant for " + subject + " has no readable validity");
      } else if (now_ > *not_after) {
        problem("permissions", path,
                "the grant for " + subject + " expired on " + utc_text(*not_after));
      } else if (now_ < *not_before) {
        problem("permissions", path,
                "the grant for " + subject + " is not valid before " + utc_text(*not_before));
      }
      return;
    }
    std::string names;
    for (const std::string& s : subjects) names += (names.empty() ? "" : "; ") + s;
    problem("permissions", path,
            "no grant for the certificate's subject " + subject +
                " (grants: " + (names.empty() ? "none" : names) + ")");
  }

 private:
  static std::string element(const std::string& xml, const std::string& tag) {
    const std::string open = "<" + tag + ">";
    const std::size_t at = xml.find(open);
    if (at == std::string::npos) return {};
    const std::size_t begin = at + open.size();
    const std::size_t end = xml.find("</" + tag + ">", begin);
    if (end == std::string::npos) return {};
    return xml.substr(begin, end - begin);
  }

  // DDS Security 1.1 9.4.1.3.2.2: xs:dateTime; without a zone it is taken as UTC.
  static std::optional<Clock::time_point> grant_time(const std::string& text) {
    std::tm tm{};
    std::istringstream in(text);
    in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
    if (in.fail()) return std::nullopt;
    return Clock::from_time_t(timegm(&tm));
  }

  Clock::time_point now_;
  std::time_t now_t_;
  std::vector<SecurityFileError> errors_;
};

std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).lexically_normal().string();
}

std::string joined(const std::vector<SecurityFileError>& errors) {
  std::string text = "DDS Security files refused:";
  for (const SecurityFileError& e : errors) text += "\n  " + describe(e);
  return text;
}

}  // namespace

std::string utc_text(Clock::time_point t) {
  const std::time_t seconds = Clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

std::string security_file_requirement(const std::string& field, const SecurityFiles& f) {
  if (field == "identity_ca" || field == "permissions_ca") return "a PEM CA certificate valid now";
  if (field == "certificate") {
    return "a PEM certificate issued by the identity CA " + f.identity_ca + ", valid now";
  }
  if (field == "private_key") return "the unencrypted PEM key of the certificate " + f.certificate;
  if (field == "governance") {
    return "a governance document S/MIME-signed by the permissions CA " + f.permissions_ca;
  }
  if (field == "permissions") {
    return "permissions S/MIME-signed by the permissions CA " + f.permissions_ca +
           ", granting the certificate's subject, valid now";
  }
  return "a readable file";
}

SubjectGuidBits subject_guid_bits(const std::string& subject) {
  using NamePtr = std::unique_ptr<X509_NAME, Deleter<X509_NAME, X509_NAME_free>>;
  if (subject.find_first_of("\\+\"") != std::string::npos) {
    throw std::invalid_argument("escapes and multi-valued RDNs are not supported: " + subject);
  }
  std::vector<std::pair<std::string, std::string>> rdns;
  std::istringstream in(subject);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto eq = part.find('=');
    const auto trim = [](std::string t) {
      const auto first = t.find_first_not_of(" \t");
      const auto last = t.find_last_not_of(" \t");
      return first == std::string::npos ? std::string() : t.substr(first, last - first + 1);
    };
    if (eq == std::string::npos) throw std::invalid_argument("no type=value in '" + part + "'");
    rdns.emplace_back(trim(part.substr(0, eq)), trim(part.substr(eq + 1)));
    if (rdns.back().first.empty() || rdns.back().second.empty()) {
      throw std::invalid_argument("an empty type or value in '" + part + "'");
    }
  }
  if (rdns.empty()) throw std::invalid_argument("an empty subject");
  // RFC 2253 writes the last RDN of the DER sequence first.
  NamePtr name(X509_NAME_new());
  for (auto it = rdns.rbegin(); it != rdns.rend(); ++it) {
    const auto* value = reinterpret_cast<const unsigned char*>(it->second.c_str());
    if (X509_NAME_add_entry_by_txt(name.get(), it->first.c_str(), MBSTRING_UTF8, value, -1, -1,
                                   0) != 1) {
      ERR_clear_error();
      throw std::invalid_argument("unknown attribute type '" + it->first + "'");
    }
  }
  unsigned char md[32];
  unsigned int length = 0;
  if (X509_NAME_digest(name.get(), EVP_sha256(), md, &length) != 1 || length != sizeof md) {
    ERR_clear_error();
    throw std::invalid_argument("cannot hash the subject");
  }
  // DDS Security 1.1 9.3.3: bit 1, then the first 47 bits of the digest.
  SubjectGuidBits bits{};
  bits[0] = static_cast<std::uint8_t>(0x80 | (md[0] >> 1));
  for (std::size_t i = 1; i < bits.size(); ++i) {
    bits[i] = static_cast<std::uint8_t>((md[i - 1] << 7) | (md[i] >> 1));
  }
  return bits;
}

bool prefix_from_subject(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix,
                         const SubjectGuidBits& bits) {
  return std::equal(bits.begin(), bits.end(), std::begin(prefix.value));
}

SecurityError::SecurityError(std::vector<SecurityFileError> errors)
    : std::runtime_error(joined(errors)), errors_(std::move(errors)) {}

std::string describe(const SecurityFileError& error) {
  return fmt::format("security.{} {}: {}", error.field, error.path.empty() ? "\"\"" : error.path,
                     error.problem);
}

SecurityFiles security_files_in(const std::string& dir, const std::string& identity) {
  const std::filesystem::path root(dir);
  const std::filesystem::path own = root / identity;
  SecurityFiles files;
  files.identity_ca = (root / "identity_ca.pem").string();
  files.certificate = (own / "cert.pem").string();
  files.private_key = (own / "key.pem").string();
  files.permissions_ca = (root / "permissions_ca.pem").string();
  files.governance = (root / "governance.p7s").string();
  files.permissions = (own / "permissions.p7s").string();
  return files;
}

SecurityIdentity check_security_files(const SecurityFiles& f, Clock::time_point now) {
  FileChecks checks(now);
  const X509Ptr identity_ca = checks.certificate("identity_ca", f.identity_ca);
  const X509Ptr cert = checks.certificate("certificate", f.certificate);
  const KeyPtr key = checks.private_key("private_key", f.private_key);
  const X509Ptr permissions_ca = checks.certificate("permissions_ca", f.permissions_ca);
  if (cert && identity_ca) {
    checks.chains_to("certificate", f.certificate, cert.get(), identity_ca.get(), f.identity_ca);
  }
  if (cert && key && X509_check_private_key(cert.get(), key.get()) != 1) {
    checks.problem("private_key", f.private_key,
                   "not the private key of the certificate " + f.certificate);
    ERR_clear_error();
  }
  if (cert && X509_check_ca(cert.get()) != 0) {
    checks.problem("certificate", f.certificate, "a CA certificate, not a participant's");
  }
  const auto governance =
      checks.signed_text("governance", f.governance, permissions_ca.get(), f.permissions_ca);
  if (governance && governance->find("<domain_access_rules>") == std::string::npos) {
    checks.problem("governance", f.governance,
                   "not a governance document (no <domain_access_rules>)");
  }
  auto permissions =
      checks.signed_text("permissions", f.permissions, permissions_ca.get(), f.permissions_ca);
  if (permissions && permissions->find("<permissions>") == std::string::npos) {
    checks.problem("permissions", f.permissions, "not a permissions document (no <permissions>)");
    permissions.reset();
  }
  SecurityIdentity identity;
  if (cert) {
    identity.subject = rfc2253(X509_get_subject_name(cert.get()));
    identity.not_after = to_time_point(X509_get0_notAfter(cert.get()));
    if (permissions) checks.grant_for(f.permissions, *permissions, identity.subject);
  }
  if (!checks.errors().empty()) throw SecurityError(checks.errors());
  return identity;
}

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& f) {
  auto& properties = qos.properties().properties();
  const auto set = [&properties](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  // Fast DDS 2.9 property names of the builtin plugins (Fast DDS documentation, "Security").
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(f.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(f.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", file_uri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace skylink::dds
