# Which module costs how many queries: the ch. 9 search, the informed policy and TSP, run on the
# same seeds with no module swapped for ground truth, then with each swapped alone (the
# scenario's `privileges`). The report's ablation table gives each swap's gain in success.
#   seekbench suite run scenarios/suites/ablation.yaml
suite: ablation
scenarios: [../thesis/ch9_policies.yaml]
seeds: 0..19
policies: [tsp, plsa]
sweep:
  privileges: [[], [target_table], [perception], [localization]]
episode: {timeout_s: 1800, memory_mb: 4096}
