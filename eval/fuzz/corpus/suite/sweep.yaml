suite: s
scenarios:
  - one.yaml
  - {file: two.yaml, overrides: {queries.count: 2}}
seeds: 0..3
policies: [tsp, random]
sweep:
  scene.objects_per_table: [1, 2]
episode: {timeout_s: 30, memory_mb: 100}
