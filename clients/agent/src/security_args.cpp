#include "skylink/agent/security_args.hpp"

#include <utility>

namespace skylink::agent {

namespace {

// The option of each SecurityFiles field, in the order of dds::SecurityFiles.
struct FileOption {
  const char* field;
  const char* flag;
  std::string dds::SecurityFiles::*member;
  const char* help;
};

constexpr FileOption kFileOptions[] = {
    {"identity_ca", "--identity-ca", &dds::SecurityFiles::identity_ca,
     "DDS Security: the identity CA certificate (PEM)"},
    {"certificate", "--certificate", &dds::SecurityFiles::certificate,
     "DDS Security: this participant's identity certificate (PEM)"},
    {"private_key", "--private-key", &dds::SecurityFiles::private_key,
     "DDS Security: the certificate's private key (PEM)"},
    {"permissions_ca", "--permissions-ca", &dds::SecurityFiles::permissions_ca,
     "DDS Security: the permissions CA certificate (PEM)"},
    {"governance", "--governance", &dds::SecurityFiles::governance,
     "DDS Security: the signed governance document (governance.p7s)"},
    {"permissions", "--permissions", &dds::SecurityFiles::permissions,
     "DDS Security: the signed permissions of this identity (permissions.p7s)"},
};

}  // namespace

void add_security_options(CLI::App& app, SecurityArgs& args, const std::string& default_identity) {
  args.identity = default_identity;
  app.add_option("--security-dir", args.dir,
                 "DDS Security on, with the files of this scripts/make-pki.sh folder (default: "
                 "security off)");
  app.add_option("--security-identity", args.identity,
                 "The identity in --security-dir whose certificate, key and permissions to use")
      ->capture_default_str();
  for (const FileOption& o : kFileOptions) {
    app.add_option(o.flag, args.files.*o.member,
                   std::string(o.help) + "; replaces the one in --security-dir");
  }
}

ResolvedSecurity resolve_security(const SecurityArgs& args, FieldErrors& errors) {
  ResolvedSecurity resolved;
  dds::SecurityConfig& config = resolved.config;
  bool any_file = false;
  for (const FileOption& o : kFileOptions) any_file = any_file || !(args.files.*o.member).empty();
  if (args.dir.empty() && !any_file) return resolved;
  config.enabled = true;
  if (!args.dir.empty()) config.files = dds::security_files_in(args.dir, args.identity);
  for (const FileOption& o : kFileOptions) {
    if (!(args.files.*o.member).empty()) config.files.*o.member = args.files.*o.member;
  }
  try {
    resolved.subject = dds::check_security_files(config.files).subject;
  } catch (const dds::SecurityError& e) {
    for (const dds::SecurityFileError& f : e.errors()) {
      const char* flag = "--security-dir";
      for (const FileOption& o : kFileOptions) {
        if (f.field == o.field) flag = o.flag;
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
