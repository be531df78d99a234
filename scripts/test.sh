#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (ctest).
# Usage: bash scripts/test.sh [--preset asan] [ctest arguments...]
#   --preset asan  builds in build-asan with AddressSanitizer and UBSan (no recover) and runs the
#                  unit and integration labels under them (CMakePresets.json's asan test preset)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=default
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --preset) [ $# -ge 2 ] || { echo "scripts/test.sh: --preset needs a name (default or asan)" >&2; exit 2; }
              preset=$2; shift 2 ;;
    --preset=*) preset=${1#--preset=}; shift ;;
    *) args+=("$1"); shift ;;
  esac
done
case "$preset" in
  default|asan) ;;
  *) echo "scripts/test.sh: unknown preset '$preset' (expected default or asan)" >&2; exit 2 ;;
esac
bash scripts/setup.sh "$preset"
ctest --preset "$preset" "${args[@]}"
