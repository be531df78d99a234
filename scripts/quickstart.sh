#!/usr/bin/env bash
# The main job: set up, build, train the robot's object models (when the code changed), and
# run the default suite (thesis ch. 9: random vs TSP vs the ground-truth bound) on a few
# seeds, ending in a summary table, out/<suite>/results.sqlite, report.md and a top-down
# picture per episode. Extra arguments go to `seekbench run` (e.g. --seeds 0..9).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bin=build/eval/seekbench
models=models/object_models.yaml
if [ ! -f "$models" ] || [ "$bin" -nt "$models" ]; then
  "$bin" train objects --out "$models"
fi
"$bin" run scenarios/thesis/ch9_policies.yaml --seeds 0..4 --workers "$(nproc)" --models "$models" "$@"
