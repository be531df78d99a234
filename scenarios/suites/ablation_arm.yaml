# What planning the arm's motion buys a delivery: the ch. 9 home with the delivery task,
# searched by the ground_truth policy, the arm's way to a grasp and back planned around what the
# camera saw (OMPL + FCL, agent.plan_arm) or interpolated straight through the ready pose.
#   seekbench suite run scenarios/suites/ablation_arm.yaml
suite: ablation_arm
scenarios:
  - file: ../thesis/ch9_policies.yaml
    overrides:
      queries.task: deliver
seeds: 0..9
policies: [ground_truth]
sweep:
  agent.plan_arm: [true, false]
episode: {timeout_s: 1800, memory_mb: 4096}
