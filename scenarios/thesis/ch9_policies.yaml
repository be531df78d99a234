# Thesis ch. 9 (summary at ch. 1.3.4): the robot, placed at random in the two-room flat of
# ch. 4 Fig. 8, is asked for five objects on five different tables; random, TSP and the
# privileged ground-truth upper bound are compared on P(first container correct) and the
# sim-time to reach the right container (inspection time excluded, as the thesis did).
name: thesis_ch9_policies
scene: {generator: thesis_two_rooms, objects_per_table: 3}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 300, start: random}
policies: [random, tsp, ground_truth]
seeds: 0..9
metrics_exclude_inspection_time: true
