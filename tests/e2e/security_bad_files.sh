#!/usr/bin/env bash
# e2e_security_bad_files: a secured program refuses to start on a bad security file, naming the
# setting and the file. From a PKI of scripts/make-pki.sh, three broken copies:
#   expired      the identities' cert.pem re-issued by the right CA for the right key, valid
#                only on 2020-01-01 (security_make_expired_cert);
#   tampered     governance.p7s with one character of its signed XML changed (the first
#                "ENCRYPT" made "ENCRYPU"): the signature no longer holds;
#   foreign      the identities' permissions.p7s taken from another make-pki.sh run: a valid
#                grant, signed by another permissions CA.
# Asserted, for each copy:
#   - skylink-netsvc --security-dir <copy> exits 2 within 10 s, its stderr naming
#     service.security.certificate / governance / permissions with the bad file's path;
#   - skylink-agent exits 2 within 10 s naming --certificate / --governance / --permissions and
#     the path, both with --security-dir <copy> and with the one bad file given by its option
#     over the valid PKI.
# The control: the valid PKI starts both (each logs "security: on").
# And make-pki.sh: --out <existing PKI> exits 2 and leaves every file as it was (checksums);
# with --force it succeeds and makes a new PKI (a new identity CA).
#   bash security_bad_files.sh <skylink-netsvc> <skylink-agent>
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=e2e_lib.sh
source "$(dirname "$0")/e2e_lib.sh"
# shellcheck source-path=SCRIPTDIR source=security_lib.sh
source "$(dirname "$0")/security_lib.sh"
e2e_init security_bad_files 31 "$1" "$2"
security_init

pki="$E2E_TMP/pki"
foreign="$E2E_TMP/foreign-pki"
security_make_pki "$pki"
security_make_pki "$foreign"
identities=(netsvc agents-fleet)

# copy_pki <name>: a copy of the valid PKI without its CA keys (what a host has).
copy_pki() {
  cp -a "$pki" "$E2E_TMP/$1"
  rm -rf "$E2E_TMP/$1/private"
}
copy_pki expired
for id in "${identities[@]}"; do
  rm -rf "$E2E_TMP/expired/$id"
  security_make_expired_cert "$pki" "$id" "$E2E_TMP/expired/$id"
done
copy_pki tampered
grep -q 'ENCRYPT' "$E2E_TMP/tampered/governance.p7s" || e2e_fail "no ENCRYPT in governance.p7s"
sed -i '0,/ENCRYPT/s//ENCRYPU/' "$E2E_TMP/tampered/governance.p7s"
if cmp -s "$pki/governance.p7s" "$E2E_TMP/tampered/governance.p7s"; then
  e2e_fail "the tampered governance.p7s is unchanged"
fi
copy_pki foreign
for id in "${identities[@]}"; do
  cp "$foreign/$id/permissions.p7s" "$E2E_TMP/foreign/$id/permissions.p7s"
done

# The control: the valid PKI passes both programs' checks.
e2e_start_service netsvc-valid --security-dir "$pki"
svc=$E2E_LAST_PID
security_expect_on netsvc-valid netsvc
e2e_stop_service "$svc" netsvc-valid
e2e_start_agent agent-valid 1 --security-dir "$pki"
agent=$E2E_LAST_PID
e2e_wait_log "$E2E_TMP/agent-valid.log" '\] security: on, identity CN=agents-fleet,' 10 "$agent"
# It waits for a service that is not there: stopped, whatever its exit code, within 10 s.
kill -TERM "$agent"
e2e_wait_gone "$agent" 10 "the control agent after SIGTERM"
wait "$agent" || true
echo "valid PKI: skylink-netsvc and skylink-agent start secured"

# expect_refused <log name> <what> <needle> <command...>: the command exits 2 within 10 s and
# its stderr (<log name>.log; stdout in <log name>.out) holds the needle (the setting, then
# ": got <path>").
expect_refused() {
  local log=$1 what=$2 needle=$3
  shift 3
  "$@" >"$E2E_TMP/$log.out" 2>"$E2E_TMP/$log.log" &
  E2E_LAST_PID=$!
  E2E_PIDS+=("$E2E_LAST_PID")
  e2e_expect_exit "$E2E_LAST_PID" 10 2 "$what"
  grep -qF -- "$needle" "$E2E_TMP/$log.log" ||
    e2e_fail "$what: its stderr does not say '$needle': $(head -c 600 "$E2E_TMP/$log.log")"
  echo "$what: exit 2, $(grep -F -- "$needle" "$E2E_TMP/$log.log" | head -n 1)"
}

# check_case <copy> <netsvc field> <agent option> <file of the copy, under an identity's
# folder as <id>/...>
check_case() {
  local copy=$1 field=$2 option=$3 file=$4 dir="$E2E_TMP/$1"
  local svc_file="$dir/${file//<id>/netsvc}" agent_file="$dir/${file//<id>/agents-fleet}"
  expect_refused "netsvc-$copy" "skylink-netsvc ($copy)" \
    "service.security.$field: got $svc_file, " \
    "$NETSVC" --config "$E2E_CONFIG" --domain "$E2E_DOMAIN" --security-dir "$dir"
  expect_refused "agent-$copy-dir" "skylink-agent --security-dir ($copy)" \
    "$option: got $agent_file, " \
    "$AGENT" --config "$E2E_CONFIG" --domain "$E2E_DOMAIN" --uavs 1 \
    --out "$E2E_TMP/agent-$copy-dir" --security-dir "$dir"
  expect_refused "agent-$copy-option" "skylink-agent $option ($copy)" \
    "$option: got $agent_file, " \
    "$AGENT" --config "$E2E_CONFIG" --domain "$E2E_DOMAIN" --uavs 1 \
    --out "$E2E_TMP/agent-$copy-option" --security-dir "$pki" "$option" "$agent_file"
}
check_case expired certificate --certificate '<id>/cert.pem'
check_case tampered governance --governance governance.p7s
check_case foreign permissions --permissions '<id>/permissions.p7s'
grep -qF '(found: expired on 2020-01-02' "$E2E_TMP/netsvc-expired.log" ||
  e2e_fail "skylink-netsvc does not say the certificate expired on 2020-01-02"

# make-pki.sh over an existing PKI: refused without --force, and nothing touched.
checksums() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
before=$(checksums "$pki")
code=0
bash "$SECURITY_MAKE_PKI" --out "$pki" >"$E2E_TMP/make-pki-again.log" 2>&1 || code=$?
((code == 2)) || e2e_fail "make-pki.sh --out <existing PKI> exited $code, expected 2"
grep -qF -- '--force' "$E2E_TMP/make-pki-again.log" ||
  e2e_fail "make-pki.sh does not point to --force: $(cat "$E2E_TMP/make-pki-again.log")"
[[ $(checksums "$pki") == "$before" ]] ||
  e2e_fail "make-pki.sh without --force changed files of the existing PKI"
echo "make-pki.sh --out <existing PKI>: exit 2, $(wc -l <<<"$before") files untouched"
code=0
bash "$SECURITY_MAKE_PKI" --out "$pki" --force >"$E2E_TMP/make-pki-force.log" 2>&1 || code=$?
((code == 0)) || e2e_fail "make-pki.sh --force exited $code: $(tail -n 5 "$E2E_TMP/make-pki-force.log")"
old_ca=$(grep -F ' ./identity_ca.pem' <<<"$before" | cut -d ' ' -f 1)
new_ca=$(checksums "$pki" | grep -F ' ./identity_ca.pem' | cut -d ' ' -f 1)
[[ -n $new_ca && $new_ca != "$old_ca" ]] || e2e_fail "make-pki.sh --force made no new identity CA"
echo "make-pki.sh --force: exit 0, a new identity CA"
