#!/usr/bin/env bash
# Every Skylink program answers --version with "<its name> <the CMake project version>" and
# exit 0.
#   bash tool_versions_test.sh <version> <program>...
set -euo pipefail
version=$1
shift
fail=0
for program in "$@"; do
  name=$(basename "$program")
  if ! got=$("$program" --version 2>&1); then
    echo "FAIL: $name --version exited non-zero: $got" >&2
    fail=1
  elif [[ $got != "$name $version" ]]; then
    echo "FAIL: $name --version printed '$got', expected '$name $version'" >&2
    fail=1
  else
    echo "ok: $got"
  fi
done
exit "$fail"
