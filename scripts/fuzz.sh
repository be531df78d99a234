#!/usr/bin/env bash
# Fuzzes each reader of what users hand the tool, and the scene generator, with libFuzzer (clang,
# ASan, UBSan, leak checks) for SECONDS each on a copy of its corpus (eval/fuzz/corpus/<target>/),
# and prints per target the executions, the edges covered and what it found.
# Usage: bash scripts/fuzz.sh [SECONDS per target, default 60] [TARGET...]
#   targets: scenario suite catalog home_prior replay_log word_vectors recognizer result_store
#            baseline generator (all when none is named)
# A crash, leak or timeout leaves its input in build-fuzz/findings/<target>-*; copy it into
# eval/fuzz/corpus/<target>/ with the fix, and the corpus test (ctest -R fuzz_corpus) keeps it.
# Exits 1 if any target found something.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario suite catalog home_prior replay_log word_vectors
                                     recognizer result_store baseline generator)
case "$seconds" in ''|*[!0-9]*) echo "scripts/fuzz.sh: SECONDS must be a number, not '$seconds'" >&2; exit 2 ;; esac
bash scripts/setup.sh fuzz
mkdir -p build-fuzz/findings
found=0
printf '%-14s %12s %8s %8s  %s\n' target executions edges corpus found
for t in "${targets[@]}"; do
  bin=build-fuzz/eval/fuzz/fuzz_$t
  [ -x "$bin" ] || { echo "scripts/fuzz.sh: no target '$t' ($bin)" >&2; exit 2; }
  work=build-fuzz/corpus/$t
  mkdir -p "$work"
  cp -n eval/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  log=build-fuzz/fuzz_$t.log
  set +e
  "$bin" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/findings/"$t"- "$work" > "$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  corp=$(ls "$work" | wc -l)
  what=none
  if [ $rc -ne 0 ]; then
    found=1
    what="$(grep -m1 -o 'ERROR: [A-Za-z]*: [a-z-]*\|ERROR: libFuzzer: [a-z-]*' "$log" || echo "exit $rc") (see $log)"
  fi
  printf '%-14s %12s %8s %8s  %s\n' "$t" "${runs:-0}" "${cov:-0}" "$corp" "$what"
done
exit $found
