# Procedural homes at three misplacement rates in one suite (it replaces three runs into three
# folders): the PLSA and expected_time against TSP and the ground-truth bound, compared paired
# on the same homes, with lines over the rate in the report.
#   seekbench suite run scenarios/suites/plsa_misplaced_sweep.yaml
suite: plsa_misplaced_sweep
scenarios: [../procedural/plsa_misplaced.yaml]
seeds: 0..9
policies: [tsp, plsa, expected_time, ground_truth]
sweep:
  scene.misplaced_rate: [0, 0.1, 0.3]
episode: {timeout_s: 1800, memory_mb: 4096}
