# Thesis ch. 8 (Fig. 6; ch. 1 Fig. 1.12): the seven-location apartment (entrance, living
# room, patio, bathroom, hallway, kitchen, bedroom), furnished from the home prior; the robot
# starts at the entrance and is asked for five objects on five different tables.
name: thesis_ch8_apartment
scene: {generator: thesis_apartment, objects_per_table: 3, misplaced_rate: 0.0}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 400, start: home}
policies: [random, tsp, ground_truth]
seeds: 0..4
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
