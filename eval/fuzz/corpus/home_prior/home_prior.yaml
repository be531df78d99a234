# The prior seekbench furnishes generated homes with (scenes::Generate, generator: procedural).
# It is data, not code: a study can generate homes with one prior and give the robot another.
#
# room_types: for each room type, how many tables (the containers) and of which kinds, which
#   other furniture stands in it (obstacles and clutter, never containers), and the weights of
#   the object groups its tables hold (normalized per room type). An object is "misplaced" when
#   it is drawn, with probability scene.misplaced_rate, from the groups this room type is least
#   likely to hold instead.
# table_kinds / furniture_kinds: size ranges in metres (length >= width), drawn per instance;
#   a table kind with `shape: round` has a disc top of diameter `length`.

room_types:
  living_room:
    tables: {count: [1, 2], kinds: [coffee_table, side_table, round_side_table]}
    furniture: [sofa, shelf]
    groups: {toys: 0.2, tech: 0.3, office: 0.1, tableware: 0.15, food: 0.05, bedroom: 0.15, tools: 0.05}
  kitchen:
    tables: {count: [1, 2], kinds: [kitchen_table, counter, round_table]}
    furniture: [cabinet]
    groups: {kitchen: 0.4, tableware: 0.3, food: 0.25, tech: 0.05}
  dining_room:
    tables: {count: [1, 1], kinds: [kitchen_table, round_table]}
    furniture: [cabinet]
    groups: {tableware: 0.6, food: 0.25, kitchen: 0.1, office: 0.05}
  bedroom:
    tables: {count: [1, 2], kinds: [nightstand, desk]}
    furniture: [bed]
    groups: {bedroom: 0.45, tech: 0.2, office: 0.15, toys: 0.1, bathroom: 0.1}
  kids_room:
    tables: {count: [1, 2], kinds: [desk, side_table]}
    furniture: [shelf]
    groups: {toys: 0.8, office: 0.15, bedroom: 0.05}
  office:
    tables: {count: [1, 2], kinds: [desk]}
    furniture: [shelf]
    groups: {office: 0.5, tech: 0.4, tools: 0.05, tableware: 0.05}
  workshop:
    tables: {count: [1, 2], kinds: [workbench]}
    furniture: [cabinet]
    groups: {tools: 0.85, tech: 0.1, office: 0.05}
  hallway:
    tables: {count: [0, 1], kinds: [console]}
    furniture: []
    groups: {tools: 0.25, tech: 0.2, office: 0.3, bedroom: 0.25}
  entrance:
    tables: {count: [0, 1], kinds: [console]}
    furniture: []
    groups: {tools: 0.3, tech: 0.3, toys: 0.2, bedroom: 0.2}
  bathroom:
    tables: {count: [0, 1], kinds: [side_table]}
    furniture: [cabinet]
    groups: {bathroom: 0.85, bedroom: 0.1, toys: 0.05}
  patio:
    tables: {count: [1, 1], kinds: [garden_table, round_table]}
    furniture: []
    groups: {tableware: 0.45, food: 0.3, toys: 0.25}
  laundry:
    tables: {count: [0, 1], kinds: [counter]}
    furniture: [cabinet]
    groups: {bathroom: 0.4, tools: 0.4, office: 0.1, kitchen: 0.1}

table_kinds:
  coffee_table: {length: [0.9, 1.2], width: [0.5, 0.65], height: [0.40, 0.48]}
  side_table: {length: [0.6, 0.8], width: [0.45, 0.6], height: [0.50, 0.65]}
  kitchen_table: {length: [1.0, 1.4], width: [0.7, 0.9], height: [0.72, 0.78]}
  counter: {length: [1.2, 1.8], width: [0.55, 0.65], height: [0.86, 0.94]}
  nightstand: {length: [0.5, 0.6], width: [0.4, 0.5], height: [0.50, 0.62]}
  desk: {length: [1.1, 1.5], width: [0.6, 0.75], height: [0.72, 0.78]}
  workbench: {length: [1.4, 1.8], width: [0.65, 0.8], height: [0.88, 1.00]}
  console: {length: [0.9, 1.2], width: [0.38, 0.45], height: [0.78, 0.88]}
  garden_table: {length: [1.0, 1.4], width: [0.8, 1.0], height: [0.70, 0.76]}
  round_table: {length: [0.9, 1.2], width: [0.9, 1.2], height: [0.72, 0.78], shape: round}
  round_side_table: {length: [0.5, 0.7], width: [0.5, 0.7], height: [0.50, 0.65], shape: round}

furniture_kinds:
  sofa: {length: [1.8, 2.2], width: [0.8, 0.95], height: [0.80, 0.90]}
  bed: {length: [1.9, 2.1], width: [1.2, 1.6], height: [0.50, 0.60]}
  shelf: {length: [0.8, 1.2], width: [0.3, 0.4], height: [1.60, 2.00]}
  cabinet: {length: [0.8, 1.2], width: [0.4, 0.55], height: [1.80, 2.00]}
