name: x
queries:
  cont: 3
sim: {timestep_s: fast}
