# Thesis ch. 9 (summary at ch. 1.3.4): the robot, placed at random in the two-room flat of
# ch. 4 Fig. 8, is asked for five objects on five different tables; random, TSP, the PLSA
# (the thesis' informed "oracle", ranking tables by semantic similarity after a passive
# learning phase), expected_time (beyond the thesis: the PLSA's similarities as probabilities,
# the order with the least expected time) and the privileged ground-truth upper bound are
# compared on P(first container correct) and the sim-time to reach the right container
# (inspection time excluded, as the thesis did).
# expected_time's temperature (0.0276) was fitted on training seeds 100..119, never evaluated
# (highest SS on the right table in 99% of their 100 queries):
#   seekbench run scenarios/thesis/ch9_policies.yaml queries.task=rank --seeds 100..119 \
#     --policies plsa --out out/ch9_training && seekbench semantics temperature out/ch9_training
name: thesis_ch9_policies
scene: {generator: thesis_two_rooms, objects_per_table: 3}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
passive_learning: {wander_s: 240, buffer_images: 30, keep_learning: false}
semantics: {fallback: tsp, temperature: 0.0276, travel_speed_mps: 0.35, inspection_s: 5}
queries: {count: 5, distinct_containers: true, timeout_s: 300, start: random}
policies: [random, tsp, plsa, expected_time, ground_truth]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
metrics_exclude_inspection_time: true
