// The DDS Security file checks: a complete PKI from scripts/make-pki.sh passes, and every way
// a file can be wrong (unset, missing, not a file, not PEM / S/MIME, expired, from another
// CA, a key or grant of another identity, a tampered signature) is an error naming the
// field and the file. apply_security hands the files to Fast DDS as file:// URIs.
#include "skylink/dds/security.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "support/test_participant.hpp"

namespace skylink::dds {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using std::chrono::system_clock;

constexpr auto kDay = std::chrono::hours(24);

// The six fields, by the name the errors give them.
const std::pair<const char*, std::string SecurityFiles::*> kFields[] = {
    {"identity_ca", &SecurityFiles::identity_ca},
    {"certificate", &SecurityFiles::certificate},
    {"private_key", &SecurityFiles::private_key},
    {"permissions_ca", &SecurityFiles::permissions_ca},
    {"governance", &SecurityFiles::governance},
    {"permissions", &SecurityFiles::permissions},
};

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool contains(const std::string& text, const std::string& part) {
  return lower(text).find(lower(part)) != std::string::npos;
}

std::string dump(const std::vector<SecurityFileError>& errors) {
  if (errors.empty()) return "  (no error)\n";
  std::string out;
  for (const SecurityFileError& error : errors) out += "  " + describe(error) + "\n";
  return out;
}

// The errors check_security_files reports, none if it passes.
std::vector<SecurityFileError> errors_of(const SecurityFiles& files,
                                         system_clock::time_point now = system_clock::now()) {
  try {
    check_security_files(files, now);
  } catch (const SecurityError& error) {
    return error.errors();
  }
  return {};
}

// An error on `field` about `path` whose problem holds every one of `parts` (any case).
::testing::AssertionResult has_error(const std::vector<SecurityFileError>& errors,
                                     const std::string& field, const std::string& path,
                                     const std::vector<std::string>& parts) {
  for (const SecurityFileError& error : errors) {
    if (error.field != field || error.path != path) continue;
    if (std::all_of(parts.begin(), parts.end(),
                    [&](const std::string& part) { return contains(error.problem, part); })) {
      return ::testing::AssertionSuccess();
    }
  }
  std::string wanted;
  for (const std::string& part : parts) wanted += " '" + part + "'";
  return ::testing::AssertionFailure() << "no error on field '" << field << "', path '" << path
                                       << "' saying" << wanted << "; got:\n"
                                       << dump(errors);
}

// Every error is on `field`, and there is at least one.
::testing::AssertionResult only_field(const std::vector<SecurityFileError>& errors,
                                      const std::string& field) {
  const bool only = !errors.empty() &&
                    std::all_of(errors.begin(), errors.end(), [&](const SecurityFileError& error) {
                      return error.field == field;
                    });
  if (only) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected errors on '" << field << "' only; got:\n"
                                       << dump(errors);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Runs the working directory elsewhere for one scope.
class CurrentPath {
 public:
  explicit CurrentPath(const fs::path& dir) : saved_(fs::current_path()) { fs::current_path(dir); }
  ~CurrentPath() {
    std::error_code ignored;
    fs::current_path(saved_, ignored);
  }
  CurrentPath(const CurrentPath&) = delete;
  CurrentPath& operator=(const CurrentPath&) = delete;

 private:
  fs::path saved_;
};

// Two PKIs made once for the suite: `pki`, the one under test, and `other`, with CAs of its
// own (a foreign deployment).
class SecurityFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "skylink-security-test-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
      setup_error_ = "mkdtemp failed for " + tmpl;
      return;
    }
    root_ = fs::weakly_canonical(tmpl);
    for (const char* name : {"pki", "other"}) {
      const fs::path log = root_ / (std::string(name) + ".log");
      const std::string command = "bash '" SKYLINK_SOURCE_DIR "/scripts/make-pki.sh' --out '" +
                                  (root_ / name).string() + "' >'" + log.string() + "' 2>&1";
      if (std::system(command.c_str()) != 0) {
        setup_error_ =
            "make-pki.sh --out " + (root_ / name).string() + " failed:\n" + read_text(log);
        return;
      }
    }
  }

  static void TearDownTestSuite() {
    if (!root_.empty()) {
      std::error_code ignored;
      fs::remove_all(root_, ignored);
    }
  }

  void SetUp() override {
    ASSERT_TRUE(setup_error_.empty()) << setup_error_;
    work_ = root_ / "work" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(work_);
  }

  static fs::path pki() { return root_ / "pki"; }
  static fs::path other() { return root_ / "other"; }
  static SecurityFiles netsvc() { return security_files_in(pki().string(), "netsvc"); }

  // A copy of the governance with one character of the signed XML changed.
  fs::path tampered_governance() const {
    std::string text = read_text(pki() / "governance.p7s");
    const auto at = text.find("ENCRYPT");
    EXPECT_NE(at, std::string::npos) << "no ENCRYPT in governance.p7s";
    if (at != std::string::npos) text[at + 6] = 'U';  // ENCRYPT -> ENCRYPU
    const fs::path path = work_ / "governance.p7s";
    write_text(path, text);
    return path;
  }

  static inline fs::path root_;
  static inline std::string setup_error_;
  fs::path work_;
};

TEST_F(SecurityFilesTest, ValidFilesPassAndGiveSubjectAndEndOfValidity) {
  const auto now = system_clock::now();
  SecurityIdentity identity;
  try {
    identity = check_security_files(netsvc(), now);
  } catch (const SecurityError& error) {
    FAIL() << "valid files rejected:\n" << dump(error.errors());
  }
  EXPECT_EQ(identity.subject, "CN=netsvc,O=Skylink");
  const auto expected = now + 365 * kDay;
  EXPECT_GT(identity.not_after, expected - kDay);
  EXPECT_LT(identity.not_after, expected + kDay);
}

TEST_F(SecurityFilesTest, EveryIdentityOfThePkiPasses) {
  for (const char* name : {"netsvc", "agents-fleet", "monitor", "stress", "discovery"}) {
    SCOPED_TRACE(name);
    const SecurityFiles files = security_files_in(pki().string(), name);
    try {
      EXPECT_EQ(check_security_files(files).subject, std::string("CN=") + name + ",O=Skylink");
    } catch (const SecurityError& error) {
      ADD_FAILURE() << "valid files rejected:\n" << dump(error.errors());
    }
  }
}

TEST_F(SecurityFilesTest, FilesInFollowTheMakePkiLayout) {
  const SecurityFiles files = security_files_in("/etc/skylink/pki", "agents-fleet");
  EXPECT_EQ(files.identity_ca, "/etc/skylink/pki/identity_ca.pem");
  EXPECT_EQ(files.certificate, "/etc/skylink/pki/agents-fleet/cert.pem");
  EXPECT_EQ(files.private_key, "/etc/skylink/pki/agents-fleet/key.pem");
  EXPECT_EQ(files.permissions_ca, "/etc/skylink/pki/permissions_ca.pem");
  EXPECT_EQ(files.governance, "/etc/skylink/pki/governance.p7s");
  EXPECT_EQ(files.permissions, "/etc/skylink/pki/agents-fleet/permissions.p7s");

  const SecurityFiles real = netsvc();
  for (const auto& [field, member] : kFields) {
    SCOPED_TRACE(field);
    EXPECT_TRUE(fs::is_regular_file(real.*member)) << real.*member;
  }
}

TEST_F(SecurityFilesTest, EmptyFieldIsAnErrorOnThatField) {
  for (const auto& [field, member] : kFields) {
    SCOPED_TRACE(field);
    SecurityFiles files = netsvc();
    files.*member = "";
    EXPECT_TRUE(has_error(errors_of(files), field, "", {"not set"}));
  }
}

TEST_F(SecurityFilesTest, MissingFileIsAnErrorNamingThePath) {
  for (const auto& [field, member] : kFields) {
    SCOPED_TRACE(field);
    SecurityFiles files = netsvc();
    files.*member = (work_ / "missing.pem").string();
    EXPECT_TRUE(has_error(errors_of(files), field, files.*member, {"no such file"}));
  }
}

TEST_F(SecurityFilesTest, DirectoryInsteadOfFileIsAnError) {
  for (const auto& [field, member] : kFields) {
    SCOPED_TRACE(field);
    SecurityFiles files = netsvc();
    files.*member = work_.string();
    EXPECT_TRUE(has_error(errors_of(files), field, files.*member, {"not a regular file"}));
  }
}

TEST_F(SecurityFilesTest, GarbageContentIsAnError) {
  const fs::path garbage = work_ / "garbage";
  write_text(garbage, "this is neither PEM nor S/MIME\n");
  const struct {
    const char* field;
    const char* problem;
  } kExpected[] = {
      {"identity_ca", "PEM certificate"}, {"certificate", "PEM certificate"},
      {"private_key", "PEM private key"}, {"permissions_ca", "PEM certificate"},
      {"governance", "S/MIME"},           {"permissions", "S/MIME"},
  };
  for (const auto& [field, problem] : kExpected) {
    SCOPED_TRACE(field);
    SecurityFiles files = netsvc();
    for (const auto& [name, member] : kFields) {
      if (name == std::string(field)) files.*member = garbage.string();
    }
    EXPECT_TRUE(has_error(errors_of(files), field, garbage.string(), {problem}));
  }
}

TEST_F(SecurityFilesTest, ExpiredCertificateIsAnError) {
  const SecurityFiles files = netsvc();
  EXPECT_TRUE(has_error(errors_of(files, system_clock::now() + 400 * kDay), "certificate",
                        files.certificate, {"expired"}));
}

TEST_F(SecurityFilesTest, NotYetValidCertificateIsAnError) {
  const SecurityFiles files = netsvc();
  EXPECT_TRUE(has_error(errors_of(files, system_clock::now() - kDay), "certificate",
                        files.certificate, {"not valid before"}));
}

TEST_F(SecurityFilesTest, CertificateOfAForeignIdentityCaIsAnError) {
  SecurityFiles files = netsvc();
  files.certificate = (other() / "netsvc" / "cert.pem").string();
  files.private_key = (other() / "netsvc" / "key.pem").string();  // its own key: only the CA
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "certificate", files.certificate, {"not issued by"}));
  EXPECT_TRUE(only_field(errors, "certificate"));
}

TEST_F(SecurityFilesTest, KeyOfAnotherIdentityIsAnError) {
  SecurityFiles files = netsvc();
  files.private_key = (pki() / "monitor" / "key.pem").string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "private_key", files.private_key,
                        {"not the private key of the certificate"}));
  EXPECT_TRUE(only_field(errors, "private_key"));
}

TEST_F(SecurityFilesTest, PermissionsSignedByAForeignCaAreAnError) {
  SecurityFiles files = netsvc();
  // A grant for the same subject, so that only the signature is wrong.
  files.permissions = (other() / "netsvc" / "permissions.p7s").string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "permissions", files.permissions, {"signature"}));
  EXPECT_TRUE(only_field(errors, "permissions"));
}

TEST_F(SecurityFilesTest, TamperedGovernanceIsAnError) {
  SecurityFiles files = netsvc();
  files.governance = tampered_governance().string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "governance", files.governance, {"signature"}));
  EXPECT_TRUE(only_field(errors, "governance"));
}

TEST_F(SecurityFilesTest, PermissionsOfAnotherIdentityHaveNoGrantForTheSubject) {
  SecurityFiles files = netsvc();
  files.permissions = (pki() / "monitor" / "permissions.p7s").string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(
      has_error(errors, "permissions", files.permissions, {"no grant", "CN=netsvc,O=Skylink"}));
  EXPECT_TRUE(only_field(errors, "permissions"));
}

TEST_F(SecurityFilesTest, SignedDocumentsOfTheWrongKindAreErrors) {
  SecurityFiles files = netsvc();
  files.governance = files.permissions;  // signed by the right CA, but a permissions document
  files.permissions = (pki() / "governance.p7s").string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "governance", files.governance, {"not a governance document"}));
  EXPECT_TRUE(has_error(errors, "permissions", files.permissions, {"not a permissions document"}));
}

TEST_F(SecurityFilesTest, CaCertificateAsParticipantCertificateIsAnError) {
  SecurityFiles files = netsvc();
  files.certificate = (pki() / "identity_ca.pem").string();
  files.private_key = (pki() / "private" / "identity_ca.key").string();
  const auto errors = errors_of(files);
  EXPECT_TRUE(has_error(errors, "certificate", files.certificate, {"a CA certificate"}));
}

// What the uav_id allocation relies on with security: a secured participant's GUID prefix
// carries its certificate's subject (DDS Security 9.3.3), and subject_guid_bits reads it from
// the subject text the checks report.
TEST_F(SecurityFilesTest, ASecuredParticipantsPrefixCarriesItsSubject) {
  ParticipantConfig config = testing::test_participant_config("security-test");
  config.security.enabled = true;
  config.security.files = security_files_in(pki().string(), "agents-fleet");
  Participant participant(config);
  const auto& prefix = participant.domain_participant().guid().guidPrefix;
  EXPECT_EQ(participant.security_identity().subject, "CN=agents-fleet,O=Skylink");
  EXPECT_TRUE(prefix_from_subject(prefix, subject_guid_bits("CN=agents-fleet,O=Skylink")));
  EXPECT_TRUE(prefix_from_subject(prefix, subject_guid_bits(" CN = agents-fleet , O=Skylink")));
  EXPECT_FALSE(prefix_from_subject(prefix, subject_guid_bits("CN=stress,O=Skylink")));
  EXPECT_FALSE(prefix_from_subject(prefix, subject_guid_bits("O=Skylink,CN=agents-fleet")));
  const auto unsecured = testing::make_test_participant("security-test-plain");
  EXPECT_FALSE(prefix_from_subject(unsecured->domain_participant().guid().guidPrefix,
                                   subject_guid_bits("CN=agents-fleet,O=Skylink")));
}

TEST(SubjectGuidBits, RefusesWhatIsNotASimpleSubject) {
  for (const char* bad : {"", "CN", "CN=", "=x", "CN=a\\,b,O=x", "CN=a+OU=b", "XYZZY=a"}) {
    EXPECT_THROW(subject_guid_bits(bad), std::invalid_argument) << bad;
  }
  EXPECT_EQ(subject_guid_bits("CN=a,O=b")[0] & 0x80, 0x80);  // DDS Security 9.3.3: bit 1 first
}

TEST_F(SecurityFilesTest, EveryProblemIsReported) {
  SecurityFiles files = netsvc();
  files.private_key = (pki() / "stress" / "key.pem").string();
  files.governance = tampered_governance().string();
  try {
    check_security_files(files);
    FAIL() << "a wrong key and a tampered governance passed";
  } catch (const SecurityError& error) {
    EXPECT_TRUE(has_error(error.errors(), "private_key", files.private_key,
                          {"not the private key of the certificate"}));
    EXPECT_TRUE(has_error(error.errors(), "governance", files.governance, {"signature"}));
    EXPECT_EQ(error.errors().size(), 2u) << dump(error.errors());
  }
}

// The value of property `name`, which must be there exactly once.
std::string property(const fdds::DomainParticipantQos& qos, const std::string& name) {
  const auto& properties = qos.properties().properties();
  const auto count = std::count_if(properties.begin(), properties.end(),
                                   [&](const auto& property) { return property.name() == name; });
  EXPECT_EQ(count, 1) << name;
  for (const auto& property : properties) {
    if (property.name() == name) return property.value();
  }
  return "(not set)";
}

void expect_security_properties(const fdds::DomainParticipantQos& qos, const SecurityFiles& abs) {
  EXPECT_EQ(property(qos, "dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(property(qos, "dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(property(qos, "dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  EXPECT_EQ(property(qos, auth + "identity_ca"), "file://" + abs.identity_ca);
  EXPECT_EQ(property(qos, auth + "identity_certificate"), "file://" + abs.certificate);
  EXPECT_EQ(property(qos, auth + "private_key"), "file://" + abs.private_key);
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  EXPECT_EQ(property(qos, access + "permissions_ca"), "file://" + abs.permissions_ca);
  EXPECT_EQ(property(qos, access + "governance"), "file://" + abs.governance);
  EXPECT_EQ(property(qos, access + "permissions"), "file://" + abs.permissions);
}

TEST_F(SecurityFilesTest, ApplySecuritySetsThePluginPropertiesWithFileUris) {
  fdds::DomainParticipantQos qos;
  apply_security(qos, netsvc());
  expect_security_properties(qos, netsvc());
}

TEST_F(SecurityFilesTest, ApplySecurityMakesRelativePathsAbsolute) {
  fdds::DomainParticipantQos qos;
  {
    const CurrentPath in_root(root_);
    apply_security(qos, security_files_in("pki", "netsvc"));
  }
  expect_security_properties(qos, netsvc());
}

TEST_F(SecurityFilesTest, DescribeNamesFieldAndPathFirst) {
  const SecurityFileError error{"certificate", "/etc/skylink/netsvc/cert.pem",
                                "expired on 2026-01-01 00:00:00 UTC"};
  const std::string text = describe(error);
  EXPECT_EQ(text.rfind("security.certificate /etc/skylink/netsvc/cert.pem: ", 0), 0u) << text;
  EXPECT_NE(text.find("expired on 2026-01-01 00:00:00 UTC"), std::string::npos) << text;

  SecurityFiles files = netsvc();
  files.private_key = (pki() / "monitor" / "key.pem").string();
  const auto errors = errors_of(files);
  ASSERT_FALSE(errors.empty());
  for (const SecurityFileError& found : errors) {
    const std::string line = describe(found);
    EXPECT_EQ(line.rfind("security." + found.field + " " + found.path + ": ", 0), 0u) << line;
  }
}

}  // namespace
}  // namespace skylink::dds
