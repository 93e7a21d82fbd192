#!/usr/bin/env bash
# make-pki.sh: the PKI of a secured Skylink deployment (DDS Security: PKI-DH authentication,
# permissions access control, AES-GCM-GMAC crypto). openssl only. docs/dds.md, "Security".
#
#   scripts/make-pki.sh [--out DIR] [--agents GROUP[,GROUP...]] [--days N]
#                       [--domains MIN-MAX] [--profile encrypt|strict|fast|sign] [--force]
#
# Makes, under DIR (default deploy/security/pki, which git ignores):
#   identity_ca.pem        the identity CA: every participant's certificate chains to it
#   permissions_ca.pem     the permissions CA: it signs the governance and every permissions
#   governance.p7s         deploy/security/governance.xml, signed (S/MIME)
#   <identity>/cert.pem    the identity certificate (ECDSA P-256), subject CN=<identity>,O=Skylink
#   <identity>/key.pem     its private key (mode 600)
#   <identity>/permissions.p7s  the grant of its role, signed (S/MIME)
#   private/               the two CA keys (mode 700): keep them off the fleet's hosts
# for the identities
#   netsvc            role service   (skylink-netsvc, every shard)
#   agents-<GROUP>    role agent     (one per agent group, default one group "fleet")
#   monitor           role monitor   (reads every Skylink topic, writes none)
#   stress            role agent     (skylink-stress's agent processes)
#   discovery         role discovery (the Discovery Server: no Skylink topic)
# Certificates and grants are valid from now for N days (default 365). The governance profile:
#   encrypt (default)  every RTPS message signed, every Skylink payload encrypted
#   strict             encrypt, plus every submessage signed for each of its readers
#                      (origin authentication; about 1/8 of the throughput, docs/performance.md)
#   fast               payloads encrypted, RTPS messages not signed (reaches 0.7 of the
#                      unsecured throughput at 1000 UAVs, where encrypt does not)
#   sign               every RTPS message signed, payloads in the clear
# All of them authenticate every participant, control every topic's readers and writers, and
# encrypt discovery and liveliness.
# Refuses to write into a DIR that holds a PKI already, unless --force.
# Exit codes: 0 done, 1 openssl failed, 2 bad usage or DIR not empty.
set -euo pipefail

readonly me=make-pki
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
templates="$repo_root/deploy/security"

usage() {
  sed -n '2,32p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

die_usage() {
  echo "$me: $*" >&2
  echo "$me: see '$0 --help'" >&2
  exit 2
}

out="$repo_root/deploy/security/pki"
agent_groups="fleet"
days=365
domains="0-232"
profile=encrypt
force=false
while (($#)); do
  case "$1" in
  --out | --agents | --days | --domains | --profile)
    (($# >= 2)) || die_usage "$1 needs a value"
    case "$1" in
    --out) out="$2" ;;
    --agents) agent_groups="$2" ;;
    --days) days="$2" ;;
    --domains) domains="$2" ;;
    --profile) profile="$2" ;;
    esac
    shift 2
    ;;
  --force) force=true && shift ;;
  -h | --help) usage && exit 0 ;;
  *) die_usage "unknown argument '$1'" ;;
  esac
done

if ! [[ $days =~ ^[0-9]+$ ]] || ((10#$days < 1 || 10#$days > 36500)); then
  die_usage "--days: got '$days', allowed 1-36500"
fi
[[ $domains =~ ^([0-9]+)-([0-9]+)$ ]] ||
  die_usage "--domains: got '$domains', allowed MIN-MAX with 0 <= MIN <= MAX <= 232"
domain_min=$((10#${BASH_REMATCH[1]}))
domain_max=$((10#${BASH_REMATCH[2]}))
((domain_min <= domain_max && domain_max <= 232)) ||
  die_usage "--domains: got '$domains', allowed MIN-MAX with 0 <= MIN <= MAX <= 232"
case "$profile" in
encrypt) rtps_protection=SIGN metadata_protection=NONE data_protection=ENCRYPT ;;
strict) rtps_protection=SIGN metadata_protection=SIGN data_protection=ENCRYPT ;;
fast) rtps_protection=NONE metadata_protection=NONE data_protection=ENCRYPT ;;
sign) rtps_protection=SIGN metadata_protection=NONE data_protection=NONE ;;
*) die_usage "--profile: got '$profile', allowed encrypt, strict, fast, sign" ;;
esac
IFS=, read -r -a groups <<<"$agent_groups"
((${#groups[@]} >= 1)) || die_usage "--agents: got '$agent_groups', allowed GROUP[,GROUP...]"
for group in "${groups[@]}"; do
  [[ $group =~ ^[a-z0-9][a-z0-9-]{0,30}$ ]] ||
    die_usage "--agents: group '$group': allowed 1-31 of a-z, 0-9 and '-', not starting with '-'"
done
command -v openssl >/dev/null || {
  echo "$me: openssl not found (Debian package openssl)" >&2
  exit 1
}

if [[ -e $out/identity_ca.pem || -e $out/private ]] && ! $force; then
  echo "$me: $out holds a PKI already; --force replaces it (every certificate and key)" >&2
  exit 2
fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "${out:?}/private" && mkdir -m 700 "$out/private"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

ssl() {
  openssl "$@" 2>"$work/openssl.err" || {
    echo "$me: openssl $1 failed:" >&2
    cat "$work/openssl.err" >&2
    exit 1
  }
}

# An ECDSA P-256 key: the curve of DDS:Auth:PKI-DH's ECDSA-SHA256 signature.
new_key() {
  ssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1"
  chmod 600 "$1"
}

# The validity window of every certificate and grant: from now, for $days days.
not_before="$(date -u +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"

make_ca() { # <name> <subject>
  new_key "$out/private/$1.key"
  ssl req -new -x509 -sha256 -days "$days" -key "$out/private/$1.key" -subj "$2" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$out/$1.pem"
}

# S/MIME signature by the permissions CA, in the clear-text form DDS Security reads.
smime_sign() { # <xml> <p7s>
  ssl smime -sign -text -in "$1" -out "$2" -signer "$out/permissions_ca.pem" \
    -inkey "$out/private/permissions_ca.key"
}

make_identity() { # <identity> <role>
  local dir="$out/$1" subject="/O=Skylink/CN=$1"
  mkdir -p "$dir"
  new_key "$dir/key.pem"
  ssl req -new -sha256 -key "$dir/key.pem" -subj "$subject" -out "$work/$1.csr"
  printf '%s\n' "basicConstraints=critical,CA:FALSE" "keyUsage=critical,digitalSignature" \
    >"$work/$1.ext"
  ssl x509 -req -sha256 -days "$days" -in "$work/$1.csr" -CA "$out/identity_ca.pem" \
    -CAkey "$out/private/identity_ca.key" -CAcreateserial -CAserial "$out/private/identity_ca.srl" \
    -extfile "$work/$1.ext" -out "$dir/cert.pem"
  # The grant's subject_name, as the certificate prints it in RFC 2253 form.
  local rfc2253
  rfc2253="$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  awk -v rules_file="$templates/permissions/$2.rules" -v subject="$rfc2253" -v grant="$1" \
    -v nb="$not_before" -v na="$not_after" -v dmin="$domain_min" -v dmax="$domain_max" '
      /@RULES@/ { while ((getline line < rules_file) > 0) print line; next }
      { gsub(/@GRANT_NAME@/, grant); gsub(/@SUBJECT@/, subject); gsub(/@NOT_BEFORE@/, nb);
        gsub(/@NOT_AFTER@/, na); gsub(/@DOMAIN_MIN@/, dmin); gsub(/@DOMAIN_MAX@/, dmax); print }
    ' "$templates/permissions/grant.xml.in" >"$dir/permissions.xml"
  smime_sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "  $dir/  role $2, subject $rfc2253"
}

make_ca identity_ca "/O=Skylink/CN=Skylink Identity CA"
make_ca permissions_ca "/O=Skylink/CN=Skylink Permissions CA"
sed -e "s/@DOMAIN_MIN@/$domain_min/" -e "s/@DOMAIN_MAX@/$domain_max/" \
  -e "s/@RTPS_PROTECTION@/$rtps_protection/" -e "s/@METADATA_PROTECTION@/$metadata_protection/" \
  -e "s/@DATA_PROTECTION@/$data_protection/" "$templates/governance.xml" >"$out/governance.xml"
smime_sign "$out/governance.xml" "$out/governance.p7s"

echo "$me: PKI in $out (valid until $not_after UTC, domains $domain_min-$domain_max, profile $profile)"
echo "  $out/identity_ca.pem, permissions_ca.pem, governance.p7s"
make_identity netsvc service
for group in "${groups[@]}"; do
  make_identity "agents-$group" agent
done
make_identity monitor monitor
make_identity stress agent
make_identity discovery discovery
echo "  $out/private/  the CA keys: keep them off the fleet's hosts"
echo "$me: use it with skylink-netsvc's 'security:' section, skylink-agent --security-dir DIR"
echo "$me: --security-identity NAME, skylink-stress --security-dir DIR (docs/dds.md, \"Security\")"
