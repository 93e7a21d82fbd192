// The DDS Security options of the programs that host agents (skylink-agent, skylink-stress):
// a scripts/make-pki.sh folder and an identity in it, or the six files one by one (a file
// given on its own replaces the folder's). docs/dds.md, "Security".
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "skylink/common/field_error.hpp"
#include "skylink/dds/security.hpp"

namespace skylink::agent {

struct SecurityArgs {
  std::string dir;           // --security-dir: DIR/identity_ca.pem, DIR/<identity>/cert.pem, ...
  std::string identity;      // --security-identity
  dds::SecurityFiles files;  // --identity-ca, --certificate, ... ("" = the folder's)
};

// Adds --security-dir, --security-identity (default `default_identity`) and the six file
// options to the app.
void add_security_options(CLI::App& app, SecurityArgs& args, const std::string& default_identity);

struct ResolvedSecurity {
  dds::SecurityConfig config;
  std::string subject;  // the certificate's subject when enabled and valid
};

// Security is enabled when --security-dir or any file option is given. The files are then
// checked (dds::check_security_files); every problem becomes an error naming the option and
// the file. Disabled: an empty SecurityConfig.
ResolvedSecurity resolve_security(const SecurityArgs& args, FieldErrors& errors);

// The start-up log line: "security: on, identity CN=...", or what off means.
std::string security_summary(const ResolvedSecurity& security, std::uint32_t domain_id);

}  // namespace skylink::agent
