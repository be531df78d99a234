# Procedural delivery: the procedural homes of homes.yaml, every query a full fetch from where it
# was asked: search, grasp (the arm planned around what the camera saw), carry back and hand
# over. Each query starts at a random free pose, where the person who asks stands.
name: procedural_deliver
scene: {generator: procedural, rooms: 7, objects_per_table: 3, misplaced_rate: 0.1}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 600, start: random, task: deliver}
policies: [ground_truth, plsa, tsp]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
