# Thesis ch. 8 as a fetch: the seven-location apartment of ch8_apartment.yaml, every query a
# full delivery from the entrance: search, grasp (the arm planned around what the camera saw),
# carry it to whoever asked (one of the two people in the home, standing or seated, somewhere
# new each time they ask) and put it into their hands. Queries ask for what the arm can take
# where it stands (targets: graspable), as the thesis' fetches did.
name: thesis_ch8_deliver
scene: {generator: thesis_apartment, objects_per_table: 3, misplaced_rate: 0.0}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
queries: {count: 5, distinct_containers: true, timeout_s: 600, start: home, task: deliver,
          targets: graspable, people: 2, seated_share: 0.5, people_move: true}
policies: [ground_truth, plsa, tsp]
seeds: 0..4
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
