# Where informed search stops paying: procedural homes (five rooms, furnished and stocked by
# scenes/data/home_prior.yaml) in which a share of the objects is misplaced (put where their
# kind is unlikely). After a passive phase, the robot is asked for five objects on five tables.
# Run it at misplaced_rate 0, 0.1 and 0.3 into separate folders:
#   for r in 0 0.1 0.3; do seekbench run scenarios/procedural/plsa_misplaced.yaml \
#     scene.misplaced_rate=$r --seeds 0..9 --out out/plsa_misplaced_$r; done
# expected_time's temperature (0.051) was fitted at misplaced_rate 0.1 on training seeds 100..119
# (highest SS on the right table in 92% of 96 queries; mean log-likelihood -0.37 vs -1.78):
#   seekbench run scenarios/procedural/plsa_misplaced.yaml queries.task=rank --seeds 100..119 \
#     --policies plsa --out out/plsa_misplaced_training && \
#   seekbench semantics temperature out/plsa_misplaced_training
name: procedural_plsa_misplaced
scene: {generator: procedural, rooms: 5, objects_per_table: 3, misplaced_rate: 0.1}
robot:
  camera: {width: 640, height: 480, depth_noise: kinect}
prior_map: rooms_and_tables
passive_learning: {wander_s: 400, buffer_images: 30, keep_learning: false}
semantics: {fallback: tsp, temperature: 0.051, travel_speed_mps: 0.35, inspection_s: 5}
queries: {count: 5, distinct_containers: true, timeout_s: 400, start: random}
policies: [random, tsp, plsa, expected_time, ground_truth]
seeds: 0..9
training_seeds: 100..119   # where choices are fitted; figures come from seeds 0..99
metrics_exclude_inspection_time: true
