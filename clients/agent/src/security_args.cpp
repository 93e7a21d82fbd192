#include "skylink/agent/security_args.hpp"

#include <algorithm>
#include <iterator>

namespace skylink::agent {

namespace {

// The option of a file: its field name with dashes, e.g. identity_ca -> --identity-ca.
std::string flag_of(const dds::SecurityFileField& field) {
  std::string flag = std::string("--") + field.name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

// What each file is, in the order of dds::kSecurityFileFields.
constexpr const char* kFileHelp[] = {
    "DDS Security: the identity CA certificate (PEM)",
    "DDS Security: this participant's identity certificate (PEM)",
    "DDS Security: the certificate's private key (PEM)",
    "DDS Security: the permissions CA certificate (PEM)",
    "DDS Security: the signed governance document (governance.p7s)",
    "DDS Security: the signed permissions of this identity (permissions.p7s)",
};
static_assert(std::size(kFileHelp) == dds::kSecurityFileFields.size());

}  // namespace

void add_security_options(CLI::App& app, SecurityArgs& args, const std::string& default_identity) {
  args.identity = default_identity;
  app.add_option("--security-dir", args.dir,
                 "DDS Security on, with the files of this scripts/make-pki.sh folder (default: "
                 "security off)");
  app.add_option("--security-identity", args.identity,
                 "The identity in --security-dir whose certificate, key and permissions to use")
      ->capture_default_str();
  for (std::size_t i = 0; i < dds::kSecurityFileFields.size(); ++i) {
    const dds::SecurityFileField& field = dds::kSecurityFileFields[i];
    app.add_option(flag_of(field), args.files.*field.member,
                   std::string(kFileHelp[i]) + "; replaces the one in --security-dir");
  }
}

ResolvedSecurity resolve_security(const SecurityArgs& args, FieldErrors& errors) {
  ResolvedSecurity resolved;
  dds::SecurityConfig& config = resolved.config;
  bool any_file = false;
  for (const dds::SecurityFileField& field : dds::kSecurityFileFields) {
    any_file = any_file || !(args.files.*field.member).empty();
  }
  if (args.dir.empty() && !any_file) return resolved;
  config.enabled = true;
  if (!args.dir.empty()) config.files = dds::security_files_in(args.dir, args.identity);
  for (const dds::SecurityFileField& field : dds::kSecurityFileFields) {
    const std::string& given = args.files.*field.member;
    if (!given.empty()) config.files.*field.member = given;
  }
  try {
    resolved.subject = dds::check_security_files(config.files).subject;
  } catch (const dds::SecurityError& e) {
    for (const dds::SecurityFileError& f : e.errors()) {
      std::string flag = "--security-dir";
      for (const dds::SecurityFileField& field : dds::kSecurityFileFields) {
        if (f.field == field.name) flag = flag_of(field);
      }
      errors.push_back(
          {flag, f.path.empty() ? "\"\"" : f.path,
           dds::security_file_requirement(f.field, config.files) + " (found: " + f.problem + ")"});
    }
  }
  return resolved;
}

std::string security_summary(const ResolvedSecurity& security, std::uint32_t domain_id) {
  if (!security.config.enabled) {
    return "security: off: any participant on domain " + std::to_string(domain_id) +
           " can read and write every Skylink topic (--security-dir, docs/dds.md \"Security\")";
  }
  return "security: on, identity " + security.subject + ", governance " +
         security.config.files.governance;
}

}  // namespace skylink::agent
