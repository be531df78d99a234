# Which module costs how many deliveries: the ch. 9 home with the delivery task, searched by the
# ground_truth policy (the target's table first, so what fails is the rest of the stack), run on
# the same seeds with no module swapped for ground truth, then with each swapped alone (the
# scenario's `privileges`), the magic grasp among them.
#   seekbench suite run scenarios/suites/ablation_delivery.yaml
suite: ablation_delivery
scenarios:
  - file: ../thesis/ch9_policies.yaml
    overrides:
      queries.task: deliver
seeds: 0..19
policies: [ground_truth]
sweep:
  privileges: [[], [grasp], [perception], [localization]]
episode: {timeout_s: 1800, memory_mb: 4096}
