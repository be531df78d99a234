# Procedural delivery: the procedural homes of homes.yaml, every query a full fetch: search,
# grasp (the arm planned around what the camera saw), carry it to whoever asked (one of the two
# people in the home, standing or seated, somewhere new each time they ask) and put it into
# their hands. Each query starts at a random free pose and asks for what the arm can take where
# it stands (targets: graspable).
name: procedural_deliver
scene: {generator: procedural, rooms: 7, objects_per_table: 3, misplaced_rate: 0.1}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 600, start: random, task: deliver,
          targets: graspable, people: 2, seated_share: 0.5, people_move: true}
policies: [ground_truth, plsa, tsp]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
