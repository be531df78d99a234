# Thesis ch. 4 sec. 4 (PLSA): in the two-room flat of Fig. 8 (tables A-E: tools, tech
# gadgets, office supplies, kitchen things, toys) the robot first wanders, passively taking
# pictures of the tables it sees (cognitive attention: 80% of the contour, < 2 m, <= 1 Hz per
# table) and learning each table's semantic vector from the labels of its last 30 pictures.
# It is then asked for 20 objects, each by its label or by another word people use for it
# ("plush", "coffee mug": words the recognizer never outputs). Success = the first table it
# would search holds the object (task: rank, as in the thesis).
#   plsa         the PLSA with semantic processing (Table 2, right column: 0.75)
#   plsa_direct  direct matching of the request's words to the labels (Table 2, left: 0.65)
#   random       a table at random (1 in 5)
# Run with perception.attention=false for the full-image ablation (Table 1: 0.4 vs 0.65 with CA).
name: thesis_ch4_plsa
scene: {generator: thesis_two_rooms, objects_per_table: 4}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
passive_learning: {wander_s: 600, buffer_images: 30, keep_learning: false}
queries: {count: 20, distinct_objects: true, wording: mixed, task: rank, start: continue}
policies: [plsa, plsa_direct, random]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
