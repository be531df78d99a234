#!/usr/bin/env bash
# The main job: set up, build, train the robot's recognizer and fit its calibration (when the
# code changed), and run the default suite (thesis ch. 9: random vs TSP vs the ground-truth
# bound) on a few seeds, ending in a summary table, out/<suite>/results.sqlite, report.md and
# a top-down picture per episode. Extra arguments go to `seekbench run` (e.g. --seeds 0..9).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bin=build/eval/seekbench
models=models/
"$bin" train recognizer --out "$models"  # skipped when up to date
"$bin" train calibration --models "$models"  # skipped when up to date
"$bin" semantics convert --out "$models/word_vectors.sbwv"  # skipped when up to date
# Seeds 0..4 unless the arguments name their own (run takes --seeds once).
seeds=(--seeds 0..4)
for arg in "$@"; do
  case "$arg" in --seeds | --seeds=*) seeds=() ;; esac
done
"$bin" run scenarios/thesis/ch9_policies.yaml "${seeds[@]}" --workers "$(nproc)" --models "$models" "$@"
