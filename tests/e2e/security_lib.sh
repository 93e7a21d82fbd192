# shellcheck shell=bash
# Helpers of the DDS Security end-to-end tests (security_*.sh; sourced after e2e_lib.sh, not
# run): a PKI of scripts/make-pki.sh, an identity whose certificate has expired, and the
# course of a secured fleet.
#
#   source "$(dirname "$0")/e2e_lib.sh"
#   source "$(dirname "$0")/security_lib.sh"
#
# make-pki.sh's grants allow any partition, so a secured test keeps e2e_lib.sh's own.

SECURITY_MAKE_PKI="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/scripts/make-pki.sh"

# security_init: after e2e_init; checks what the tests need.
security_init() {
  [[ -r $SECURITY_MAKE_PKI ]] || e2e_fail "scripts/make-pki.sh not readable: $SECURITY_MAKE_PKI"
  command -v openssl >/dev/null || e2e_fail "openssl not found"
}

# security_peer <skylink-hostile-peer>: the peer's path, in PEER.
security_peer() {
  PEER=$1
  [[ -x $PEER ]] || e2e_fail "skylink-hostile-peer not executable: '$PEER'"
}

# security_make_pki <dir>: a fresh PKI in <dir> (make-pki.sh; its output in <dir>.make-pki.out).
security_make_pki() {
  bash "$SECURITY_MAKE_PKI" --out "$1" >"$1.make-pki.out" 2>&1 ||
    e2e_fail "make-pki.sh --out $1 failed: $(tail -n 5 "$1.make-pki.out")"
}

# security_make_expired_cert <pki dir> <identity> <out dir>: <out dir> becomes a copy of the
# identity's folder (key.pem, permissions.p7s) whose cert.pem is re-issued by the PKI's
# identity CA for the same key and subject (/O=Skylink/CN=<identity>), valid only on
# 2020-01-01: a certificate from the right CA that expired long ago.
security_make_expired_cert() {
  local pki=$1 identity=$2 out=$3 work
  [[ -d $pki/$identity && -r $pki/private/identity_ca.key ]] ||
    e2e_fail "security_make_expired_cert: no identity $identity or CA key in $pki"
  work=$(mktemp -d "$E2E_TMP/expired-ca.XXXXXX")
  mkdir -p "$out"
  cp -p "$pki/$identity/key.pem" "$pki/$identity/permissions.p7s" "$out/"
  # A throwaway `openssl ca` setup: only it sets both ends of the validity (OpenSSL 3.0's
  # x509 -req counts -days from now).
  : >"$work/index.txt"
  echo 1000 >"$work/serial"
  cat >"$work/ca.cnf" <<EOF
[ca]
default_ca = throwaway
[throwaway]
database = $work/index.txt
new_certs_dir = $work
serial = $work/serial
default_md = sha256
policy = subject
x509_extensions = identity
unique_subject = no
[subject]
organizationName = supplied
commonName = supplied
[identity]
basicConstraints = critical,CA:FALSE
keyUsage = critical,digitalSignature
EOF
  if ! openssl req -new -sha256 -key "$out/key.pem" -subj "/O=Skylink/CN=$identity" \
    -out "$work/cert.csr" >"$work/openssl.err" 2>&1; then
    e2e_fail "security_make_expired_cert: openssl req failed: $(cat "$work/openssl.err")"
  fi
  if ! openssl ca -batch -notext -config "$work/ca.cnf" -cert "$pki/identity_ca.pem" \
    -keyfile "$pki/private/identity_ca.key" -startdate 20200101000000Z \
    -enddate 20200102000000Z -in "$work/cert.csr" -out "$out/cert.pem" \
    >"$work/openssl.err" 2>&1; then
    e2e_fail "security_make_expired_cert: openssl ca failed: $(cat "$work/openssl.err")"
  fi
  rm -rf "$work"
}

# security_log_line <log name>: the log's "security: ..." start-up line (fails without one).
security_log_line() {
  local line
  line=$(grep -E '\] security: (on|off)' "$E2E_TMP/$1.log" | head -n 1)
  [[ -n $line ]] || e2e_fail "$1.log has no 'security: on|off' line"
  echo "$line"
}

# security_expect_on <log name> <identity>: the program logged security on as that identity.
security_expect_on() {
  local line
  line=$(security_log_line "$1")
  [[ $line == *"security: on, identity CN=$2,O=Skylink"* ]] ||
    e2e_fail "$1.log: expected 'security: on, identity CN=$2,O=Skylink', got: $line"
}

# security_expect_off <log name>: the program logged security off.
security_expect_off() {
  local line
  line=$(security_log_line "$1")
  [[ $line == *"security: off: "* ]] || e2e_fail "$1.log: expected 'security: off', got: $line"
}

# security_peer_prefix <log name>: the GUID prefix the hostile peer printed when it joined.
security_peer_prefix() {
  sed -nE 's/^skylink-hostile-peer: joined participant=([0-9a-f.]+) .*/\1/p' \
    "$E2E_TMP/$1.log" | head -n 1
}

# security_peer_count <log name> <kind>: the count the peer printed for an action kind.
security_peer_count() {
  sed -nE "s/^skylink-hostile-peer: action=$2 count=([0-9]+)\$/\\1/p" "$E2E_TMP/$1.log" |
    tail -n 1
}

# security_start_peer <log name> <peer flags...>: the hostile peer on the test's domain (and
# partition, if any); returns once it printed its joined line. E2E_LAST_PID.
security_start_peer() {
  local log=$1 partition=()
  shift
  if [[ -n $E2E_PARTITION ]]; then partition=(--partition "$E2E_PARTITION"); fi
  e2e_start "$log" "$PEER" --domain "$E2E_DOMAIN" "${partition[@]}" "$@"
  e2e_wait_log "$E2E_TMP/$log.log" '^skylink-hostile-peer: joined participant=' 30 \
    "$E2E_LAST_PID"
}

# security_fly <log name> <uav ids> [agent flags...]: an agent process from start to its exit,
# which must be 0 within 60 s, and its outputs complete (e2e_check_outputs, ids a-b).
security_fly() {
  local log=$1 uavs=$2
  shift 2
  e2e_start_agent "$log" "$uavs" --policy ucb --timeout-s 30 "$@"
  e2e_expect_exit "$E2E_LAST_PID" 60 0 "the agent ($log, uavs $uavs)"
  e2e_check_outputs "$E2E_TMP/$log" "${uavs%-*}" "${uavs#*-}"
}

# security_same_flights <dir> <first id> <reference dir> <reference first id> <n> [summary]:
# for k < n, UAV first + k's segments.csv is byte for byte that of the reference's UAV
# reference_first + k; with "summary", summary.json too, but for its compute_s line (the
# flight's wall time, which no two runs share).
security_same_flights() {
  local dir=$1 first=$2 ref=$3 ref_first=$4 n=$5 with_summary=${6:-} k ours theirs
  for ((k = 0; k < n; ++k)); do
    ours="$dir/uav-$((first + k))"
    theirs="$ref/uav-$((ref_first + k))"
    cmp -s "$ours/segments.csv" "$theirs/segments.csv" || {
      diff "$theirs/segments.csv" "$ours/segments.csv" | head -n 6 >&2 || true
      e2e_fail "$ours/segments.csv differs from $theirs/segments.csv"
    }
    [[ $with_summary == summary ]] || continue
    cmp -s <(grep -v '^  "compute_s": ' "$ours/summary.json") \
      <(grep -v '^  "compute_s": ' "$theirs/summary.json") || {
      diff "$theirs/summary.json" "$ours/summary.json" | head -n 8 >&2 || true
      e2e_fail "$ours/summary.json differs from $theirs/summary.json (beyond compute_s)"
    }
  done
}
