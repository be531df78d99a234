# The CI smoke suite: the ch. 9 flat, small and short, every kind of policy (uninformed,
# semantic after a passive phase, privileged), two clutter levels; and the ch. 8 apartment's
# delivery (search, grasp, carry, hand over) with the privileged and the semantic policy on two
# seeds. CI runs it with the test models and gates on baselines/smoke.json:
#   seekbench suite run scenarios/suites/smoke.yaml --models build/eval/test_recognizer.yml.gz \
#     --out build/smoke && seekbench regress --baseline baselines/smoke.json build/smoke
# After an intended change: the same with `regress ... --update`, and commit the baseline.
suite: smoke
scenarios:
  - file: ../thesis/ch9_policies.yaml
    overrides:
      robot.camera: {width: 320, height: 240, depth_noise: kinect}
      passive_learning.wander_s: 60
      queries.count: 2
  - file: ../thesis/ch8_deliver.yaml
    overrides:
      robot.camera: {width: 320, height: 240, depth_noise: kinect}
      queries.count: 2
      seeds: 0..1
      policies: [ground_truth, plsa]
seeds: 0..2
policies: [random, tsp, plsa, ground_truth]
sweep:
  scene.objects_per_table: [2, 3]
episode: {timeout_s: 600, memory_mb: 4000}
