#!/usr/bin/env bash
# Secured against unsecured in the same run: skylink-stress of one build, taking turns
# (plain encrypt strict plain encrypt strict ...), REPS runs each (default 3), on the same
# configuration. plain: no DDS Security; encrypt, strict, fast, sign: the governance profiles of
# scripts/make-pki.sh --profile (encrypt is the default: RTPS messages signed, payloads
# encrypted; strict adds a signature per submessage and reader; sign leaves payloads in the
# clear). Prints one line per run, the median of each figure per variant, and each variant's
# medians over plain's.
#   bash scripts/stress-security.sh BUILD_DIR NAME -- <skylink-stress options>
# e.g. bash scripts/stress-security.sh build u1000-udp -- --uavs 1000 --procs 4 --udp-only
# VARIANTS="plain encrypt sign" picks the variants. Outputs in out/stress-security/<NAME>-<variant>-<run>/.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() {
  echo "usage: $0 BUILD_DIR NAME -- <skylink-stress options>" >&2
  exit 2
}
[ $# -ge 3 ] || usage
build=$1 name=$2
shift 2
[ "$1" = "--" ] || usage
shift
reps=${REPS:-3}
read -r -a variants <<<"${VARIANTS:-plain encrypt strict}"
out=out/stress-security
stress="$build/clients/stress/skylink-stress"
[ -x "$stress" ] || {
  echo "$0: no $stress (build it first)" >&2
  exit 2
}
mkdir -p "$out"
for profile in encrypt strict fast sign; do
  [ -e "$out/pki-$profile/identity_ca.pem" ] ||
    bash scripts/make-pki.sh --out "$out/pki-$profile" --profile "$profile" >/dev/null
done
for r in $(seq 1 "$reps"); do
  for variant in "${variants[@]}"; do
    case $variant in
    plain) security=() ;;
    encrypt | strict | fast | sign) security=(--security-dir "$out/pki-$variant") ;;
    *) echo "$0: unknown variant '$variant' (plain, encrypt, strict, fast, sign)" >&2 && exit 2 ;;
    esac
    dir="$out/$name-$variant-$r"
    rm -rf "$dir"
    "$stress" "$@" "${security[@]}" --out "$dir" >"$dir.txt" 2>"$dir.err" ||
      echo "$name-$variant-$r: skylink-stress exited with $? (see $dir.txt)"
  done
done
python3 scripts/stress_table.py "$out" "$name" "$reps" "${variants[@]}"
