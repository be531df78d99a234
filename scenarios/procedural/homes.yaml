# Procedural homes: seven rooms, furnished and stocked by scenes/data/home_prior.yaml, with a
# tenth of the objects misplaced (put where their kind is unlikely).
name: procedural_homes
scene: {generator: procedural, rooms: 7, objects_per_table: 3, misplaced_rate: 0.1}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 400, start: random}
policies: [random, tsp, ground_truth]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
