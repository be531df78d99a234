# The ch. 8 apartment without its tables on the map (beyond the thesis, which cites frontier
# exploration, Yamauchi 1997, as the basic approach): the robot knows walls, doors and rooms,
# explores for tables with its head camera and searches what it finds. `prior_map: none` gives
# it only the home's bounding rectangle. ground_truth names tables of the prior map: not here.
name: thesis_ch8_explore
scene: {generator: thesis_apartment, objects_per_table: 3, misplaced_rate: 0.0}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms
queries: {count: 5, distinct_containers: true, timeout_s: 400, start: home}
policies: [frontier, tsp, random]
seeds: 0..4
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
