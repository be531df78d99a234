# The household object catalog (scenes::Catalog). Adding an object is adding one entry.
#
# profiles: closed (radius, z) outlines for surfaces of revolution, both in [0, 1]; they start
#   and end on the axis and run up the outside (and back down the inside when hollow).
# models: name -> entry, where
#   category   kitchen | tableware | food | tools | tech | office | toys | bathroom | bedroom
#   synonyms   other words people use for it (read by the semantic model)
#   size       [[x_min, x_max], [y_min, y_max], [z_min, z_max]] in metres; x the long side
#   proportional  true: x and y scale together (round things stay round)
#   mass, friction   mass range (kg) and sliding friction
#   colors     body colours an instance draws from (jittered); accents likewise
#   patterns   texture patterns an instance draws from (plain stripes label logo dots checker grain)
#   label      the word a "label" pattern prints (default: the name's first word)
#   parts      the shape, in the instance's bounding box: `at` is a part's centre (x, y in
#              [-0.5, 0.5], z in [0, 1] from the bottom) and `extent` its size, both as
#              fractions of the instance size; shape box | cylinder | sphere | capsule |
#              revolve (with a profile) | handle (a bow in the xz-plane on the +x side);
#              axis x | y | z for round shapes; paint main | accent | dark | light | metal;
#              collide: false for details the gripper never touches.

profiles:
  cup: [[0, 0], [0.82, 0], [1, 1], [0.9, 1], [0.74, 0.08], [0, 0.08]]
  mug: [[0, 0], [1, 0], [1, 1], [0.88, 1], [0.88, 0.07], [0, 0.07]]
  glass: [[0, 0], [0.85, 0], [1, 1], [0.93, 1], [0.8, 0.1], [0, 0.1]]
  bowl: [[0, 0], [0.55, 0], [0.8, 0.25], [0.97, 0.6], [1, 1], [0.93, 1], [0.89, 0.62], [0.73, 0.33], [0.5, 0.13], [0, 0.13]]
  plate: [[0, 0], [0.7, 0], [1, 0.8], [1, 1], [0.94, 1], [0.68, 0.4], [0, 0.4]]
  pot: [[0, 0], [1, 0], [1, 1], [0.93, 1], [0.93, 0.05], [0, 0.05]]
  bottle: [[0, 0], [1, 0], [1, 0.62], [0.9, 0.72], [0.42, 0.84], [0.4, 1], [0, 1]]
  slim_bottle: [[0, 0], [1, 0], [1, 0.75], [0.55, 0.88], [0.5, 1], [0, 1]]
  can: [[0, 0], [0.92, 0], [1, 0.05], [1, 0.95], [0.92, 1], [0, 1]]
  jar: [[0, 0], [1, 0], [1, 0.8], [0.85, 0.86], [0.85, 1], [0, 1]]
  vase: [[0, 0], [0.7, 0], [1, 0.35], [0.8, 0.7], [0.5, 0.85], [0.65, 1], [0, 1]]
  wine_glass: [[0, 0], [0.75, 0], [0.75, 0.04], [0.12, 0.08], [0.1, 0.5], [0.62, 0.58], [0.82, 0.8], [0.8, 1], [0.72, 1], [0.72, 0.82], [0, 0.64]]
  kettle: [[0, 0], [1, 0], [0.97, 0.6], [0.65, 0.93], [0.3, 1], [0, 1]]
  dome: [[0, 0], [1, 0], [1, 0.3], [0.8, 0.75], [0.4, 1], [0, 1]]
  cone: [[0, 0], [1, 0], [0.55, 1], [0, 1]]
  spinning_top: [[0, 0], [0.1, 0], [1, 0.5], [0.9, 0.7], [0.15, 0.75], [0.15, 1], [0, 1]]
  pump_bottle: [[0, 0], [1, 0], [1, 0.78], [0.6, 0.86], [0.3, 0.88], [0.3, 1], [0, 1]]

models:
  # --- kitchen ---------------------------------------------------------------------------
  cooking_pot:
    category: kitchen
    synonyms: [pot, saucepan, stockpot]
    size: [[0.26, 0.32], [0.18, 0.22], [0.12, 0.16]]
    mass: [0.8, 1.4]
    friction: 0.8
    colors: [[0.7, 0.7, 0.72], [0.15, 0.15, 0.16], [0.7, 0.15, 0.1]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: pot, at: [-0.12, 0, 0.5], extent: [0.76, 1, 1]}
      - {shape: box, at: [0.38, 0, 0.9], extent: [0.24, 0.14, 0.1], paint: dark}
  frying_pan:
    category: kitchen
    synonyms: [pan, skillet]
    size: [[0.38, 0.46], [0.22, 0.28], [0.05, 0.07]]
    mass: [0.6, 1.0]
    friction: 0.8
    colors: [[0.12, 0.12, 0.13], [0.3, 0.3, 0.32]]
    accents: [[0.35, 0.2, 0.1]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: pot, at: [-0.2, 0, 0.5], extent: [0.6, 1, 1]}
      - {shape: box, at: [0.3, 0, 0.8], extent: [0.4, 0.14, 0.3], paint: accent}
  kettle:
    category: kitchen
    synonyms: [tea kettle, water boiler]
    size: [[0.2, 0.24], [0.15, 0.18], [0.2, 0.25]]
    mass: [0.8, 1.2]
    friction: 0.8
    colors: [[0.8, 0.8, 0.82], [0.85, 0.2, 0.15], [0.95, 0.95, 0.93]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain, logo]
    parts:
      - {shape: revolve, profile: kettle, at: [-0.12, 0, 0.42], extent: [0.76, 1, 0.84]}
      - {shape: handle, at: [0.26, 0, 0.55], extent: [0.24, 0.12, 0.75], paint: accent}
      - {shape: box, at: [0, 0, 0.92], extent: [0.2, 0.1, 0.16], paint: accent, collide: false}
  cutting_board:
    category: kitchen
    synonyms: [chopping board, board]
    size: [[0.3, 0.4], [0.2, 0.26], [0.015, 0.025]]
    mass: [0.4, 0.8]
    friction: 0.9
    colors: [[0.78, 0.6, 0.38], [0.66, 0.48, 0.3]]
    accents: [[0.5, 0.35, 0.2]]
    patterns: [grain]
    parts:
      - {shape: box}
  spatula:
    category: kitchen
    synonyms: [turner, flipper]
    size: [[0.28, 0.33], [0.07, 0.09], [0.02, 0.03]]
    mass: [0.08, 0.15]
    friction: 0.8
    colors: [[0.15, 0.15, 0.15], [0.85, 0.3, 0.2]]
    accents: [[0.6, 0.6, 0.62]]
    patterns: [plain]
    parts:
      - {shape: box, at: [-0.32, 0, 0.2], extent: [0.36, 1, 0.4]}
      - {shape: capsule, axis: x, at: [0.18, 0, 0.5], extent: [0.64, 0.3, 1], paint: accent}
  ladle:
    category: kitchen
    synonyms: [soup ladle, scoop]
    size: [[0.3, 0.34], [0.08, 0.1], [0.05, 0.07]]
    mass: [0.1, 0.2]
    friction: 0.8
    colors: [[0.7, 0.7, 0.72], [0.12, 0.12, 0.12]]
    accents: [[0.12, 0.12, 0.12]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: bowl, at: [-0.36, 0, 0.5], extent: [0.28, 1, 1]}
      - {shape: capsule, axis: x, at: [0.14, 0, 0.15], extent: [0.72, 0.2, 0.3], paint: accent}
  salt_shaker:
    category: kitchen
    synonyms: [salt, pepper shaker, cruet]
    size: [[0.035, 0.045], [0.035, 0.045], [0.08, 0.11]]
    proportional: true
    mass: [0.06, 0.12]
    friction: 0.7
    colors: [[0.95, 0.95, 0.95], [0.15, 0.15, 0.15], [0.75, 0.8, 0.85]]
    accents: [[0.7, 0.7, 0.72]]
    patterns: [plain, dots]
    parts:
      - {shape: revolve, profile: jar, at: [0, 0, 0.42], extent: [1, 1, 0.84]}
      - {shape: revolve, profile: dome, at: [0, 0, 0.92], extent: [0.86, 0.86, 0.16], paint: metal}
  blender:
    category: kitchen
    synonyms: [mixer, smoothie maker]
    size: [[0.1, 0.12], [0.1, 0.12], [0.3, 0.38]]
    proportional: true
    mass: [1.2, 1.8]
    friction: 0.8
    colors: [[0.15, 0.15, 0.16], [0.9, 0.9, 0.9]]
    accents: [[0.6, 0.75, 0.85]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.15], extent: [1, 1, 0.3]}
      - {shape: revolve, profile: glass, at: [0, 0, 0.65], extent: [0.8, 0.8, 0.7], paint: accent}
  # --- tableware -------------------------------------------------------------------------
  mug:
    category: tableware
    synonyms: [coffee mug, cup, tea mug]
    size: [[0.11, 0.13], [0.08, 0.09], [0.09, 0.11]]
    mass: [0.25, 0.4]
    friction: 0.8
    colors: [[0.95, 0.95, 0.92], [0.2, 0.3, 0.7], [0.8, 0.2, 0.2], [0.2, 0.55, 0.3], [0.15, 0.15, 0.15]]
    accents: [[0.1, 0.1, 0.1], [0.9, 0.8, 0.2], [0.95, 0.95, 0.95]]
    patterns: [plain, stripes, logo, dots, label]
    label: coffee
    parts:
      - {shape: revolve, profile: mug, at: [-0.14, 0, 0.5], extent: [0.72, 1, 1]}
      - {shape: handle, at: [0.33, 0, 0.5], extent: [0.34, 0.14, 0.7]}
  cup:
    category: tableware
    synonyms: [teacup, beaker, paper cup]
    size: [[0.07, 0.09], [0.07, 0.09], [0.08, 0.11]]
    proportional: true
    mass: [0.05, 0.2]
    friction: 0.8
    colors: [[0.95, 0.95, 0.95], [0.6, 0.8, 0.95], [0.95, 0.7, 0.3]]
    accents: [[0.3, 0.2, 0.1], [0.1, 0.4, 0.7]]
    patterns: [plain, stripes, dots]
    parts:
      - {shape: revolve, profile: cup}
  drinking_glass:
    category: tableware
    synonyms: [glass, tumbler, water glass]
    size: [[0.065, 0.08], [0.065, 0.08], [0.1, 0.14]]
    proportional: true
    mass: [0.15, 0.3]
    friction: 0.7
    colors: [[0.75, 0.85, 0.9], [0.7, 0.8, 0.75]]
    accents: [[0.9, 0.9, 0.95]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: glass}
  wine_glass:
    category: tableware
    synonyms: [goblet, stemware]
    size: [[0.07, 0.085], [0.07, 0.085], [0.16, 0.2]]
    proportional: true
    mass: [0.12, 0.2]
    friction: 0.7
    colors: [[0.8, 0.88, 0.92]]
    accents: [[0.9, 0.9, 0.95]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: wine_glass}
  plate:
    category: tableware
    synonyms: [dish, dinner plate]
    size: [[0.2, 0.26], [0.2, 0.26], [0.02, 0.03]]
    proportional: true
    mass: [0.3, 0.6]
    friction: 0.8
    colors: [[0.96, 0.96, 0.94], [0.85, 0.9, 0.95], [0.9, 0.85, 0.7]]
    accents: [[0.2, 0.3, 0.6], [0.6, 0.2, 0.2]]
    patterns: [plain, stripes]
    parts:
      - {shape: revolve, profile: plate}
  bowl:
    category: tableware
    synonyms: [dish, cereal bowl, soup bowl]
    size: [[0.13, 0.18], [0.13, 0.18], [0.06, 0.08]]
    proportional: true
    mass: [0.2, 0.45]
    friction: 0.8
    colors: [[0.95, 0.55, 0.2], [0.95, 0.95, 0.92], [0.3, 0.5, 0.7]]
    accents: [[0.2, 0.2, 0.2], [0.95, 0.95, 0.95]]
    patterns: [plain, stripes, dots]
    parts:
      - {shape: revolve, profile: bowl}
  teapot:
    category: tableware
    synonyms: [tea pot, kettle]
    size: [[0.22, 0.26], [0.14, 0.16], [0.14, 0.17]]
    mass: [0.5, 0.9]
    friction: 0.8
    colors: [[0.95, 0.95, 0.92], [0.5, 0.25, 0.15], [0.3, 0.45, 0.6]]
    accents: [[0.15, 0.15, 0.15], [0.8, 0.7, 0.2]]
    patterns: [plain, dots, logo]
    parts:
      - {shape: revolve, profile: kettle, at: [0, 0, 0.45], extent: [0.6, 1, 0.9]}
      - {shape: handle, at: [0.4, 0, 0.5], extent: [0.2, 0.1, 0.6]}
      - {shape: capsule, axis: x, at: [-0.38, 0, 0.55], extent: [0.24, 0.12, 0.12], collide: false}
  pitcher:
    category: tableware
    synonyms: [jug, water jug, carafe]
    size: [[0.15, 0.18], [0.1, 0.12], [0.18, 0.24]]
    mass: [0.4, 0.8]
    friction: 0.8
    colors: [[0.8, 0.88, 0.92], [0.95, 0.95, 0.92]]
    accents: [[0.2, 0.3, 0.6]]
    patterns: [plain, stripes]
    parts:
      - {shape: revolve, profile: mug, at: [-0.12, 0, 0.5], extent: [0.76, 1, 1]}
      - {shape: handle, at: [0.35, 0, 0.55], extent: [0.3, 0.12, 0.7]}
  # --- food ------------------------------------------------------------------------------
  cereal_box:
    category: food
    synonyms: [cereal, breakfast cereal, cornflakes]
    size: [[0.19, 0.24], [0.06, 0.08], [0.26, 0.31]]
    mass: [0.35, 0.6]
    friction: 0.7
    colors: [[0.9, 0.85, 0.3], [0.9, 0.35, 0.15], [0.3, 0.55, 0.85], [0.95, 0.95, 0.9]]
    accents: [[0.7, 0.1, 0.1], [0.1, 0.2, 0.6], [0.1, 0.5, 0.2]]
    patterns: [label, logo, stripes]
    label: flakes
    parts:
      - {shape: box}
  milk_carton:
    category: food
    synonyms: [milk, carton]
    size: [[0.07, 0.095], [0.07, 0.095], [0.2, 0.26]]
    proportional: true
    mass: [0.5, 1.05]
    friction: 0.7
    colors: [[0.95, 0.95, 0.95], [0.85, 0.9, 0.95]]
    accents: [[0.2, 0.4, 0.8], [0.1, 0.6, 0.3]]
    patterns: [label, stripes]
    label: milk
    parts:
      - {shape: box, at: [0, 0, 0.44], extent: [1, 1, 0.88]}
      - {shape: box, at: [0, 0, 0.94], extent: [1, 0.2, 0.12], paint: light}
  soda_can:
    category: food
    synonyms: [can, soft drink, soda, coke]
    size: [[0.062, 0.068], [0.062, 0.068], [0.115, 0.125]]
    proportional: true
    mass: [0.33, 0.38]
    friction: 0.6
    colors: [[0.85, 0.1, 0.1], [0.1, 0.3, 0.8], [0.2, 0.7, 0.3], [0.8, 0.8, 0.82]]
    accents: [[0.95, 0.95, 0.95], [0.1, 0.1, 0.1]]
    patterns: [label, stripes, logo]
    label: cola
    parts:
      - {shape: revolve, profile: can}
  soup_can:
    category: food
    synonyms: [tin, canned food, can of soup]
    size: [[0.07, 0.085], [0.07, 0.085], [0.09, 0.12]]
    proportional: true
    mass: [0.35, 0.45]
    friction: 0.6
    colors: [[0.8, 0.15, 0.12], [0.75, 0.75, 0.78], [0.9, 0.75, 0.2]]
    accents: [[0.95, 0.95, 0.95], [0.1, 0.1, 0.1]]
    patterns: [label]
    label: soup
    parts:
      - {shape: revolve, profile: can}
  juice_bottle:
    category: food
    synonyms: [juice, orange juice]
    size: [[0.07, 0.085], [0.07, 0.085], [0.2, 0.25]]
    proportional: true
    mass: [0.6, 1.0]
    friction: 0.7
    colors: [[0.95, 0.6, 0.1], [0.9, 0.2, 0.3], [0.6, 0.8, 0.2]]
    accents: [[0.95, 0.95, 0.95], [0.1, 0.4, 0.1]]
    patterns: [label]
    label: juice
    parts:
      - {shape: revolve, profile: bottle}
  cracker_box:
    category: food
    synonyms: [crackers, biscuits, cookies]
    size: [[0.16, 0.22], [0.05, 0.07], [0.18, 0.22]]
    mass: [0.2, 0.45]
    friction: 0.7
    colors: [[0.85, 0.2, 0.15], [0.95, 0.8, 0.4], [0.2, 0.5, 0.3]]
    accents: [[0.95, 0.95, 0.9], [0.2, 0.1, 0.05]]
    patterns: [label, logo]
    label: crisp
    parts:
      - {shape: box}
  jam_jar:
    category: food
    synonyms: [jam, jelly, preserves, jar]
    size: [[0.065, 0.08], [0.065, 0.08], [0.09, 0.12]]
    proportional: true
    mass: [0.3, 0.45]
    friction: 0.7
    colors: [[0.6, 0.1, 0.2], [0.85, 0.45, 0.1], [0.4, 0.1, 0.4]]
    accents: [[0.95, 0.9, 0.8]]
    patterns: [label]
    label: jam
    parts:
      - {shape: revolve, profile: jar, at: [0, 0, 0.45], extent: [1, 1, 0.9]}
      - {shape: cylinder, at: [0, 0, 0.95], extent: [0.9, 0.9, 0.1], paint: metal}
  water_bottle:
    category: food
    synonyms: [bottle, water, flask, bottle of water]
    size: [[0.065, 0.08], [0.065, 0.08], [0.22, 0.28]]
    proportional: true
    mass: [0.4, 0.8]
    friction: 0.7
    colors: [[0.6, 0.8, 0.92], [0.15, 0.55, 0.3], [0.3, 0.5, 0.85]]
    accents: [[0.95, 0.95, 0.95], [0.1, 0.3, 0.7]]
    patterns: [label, plain]
    label: aqua
    parts:
      - {shape: revolve, profile: bottle}
  # --- tools -----------------------------------------------------------------------------
  hammer:
    category: tools
    synonyms: [mallet, claw hammer]
    size: [[0.28, 0.34], [0.09, 0.12], [0.03, 0.04]]
    mass: [0.45, 0.7]
    friction: 0.9
    colors: [[0.55, 0.35, 0.2], [0.8, 0.15, 0.1], [0.15, 0.15, 0.15]]
    accents: [[0.6, 0.6, 0.62]]
    patterns: [plain, grain]
    parts:
      - {shape: box, at: [-0.08, 0, 0.5], extent: [0.84, 0.32, 0.8]}
      - {shape: box, at: [0.42, 0, 0.5], extent: [0.16, 1, 1], paint: metal}
  screwdriver:
    category: tools
    synonyms: [driver, phillips screwdriver]
    size: [[0.18, 0.24], [0.028, 0.035], [0.028, 0.035]]
    mass: [0.06, 0.12]
    friction: 0.9
    colors: [[0.85, 0.15, 0.1], [0.95, 0.8, 0.1], [0.1, 0.3, 0.8]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain, stripes]
    parts:
      - {shape: cylinder, axis: x, at: [-0.28, 0, 0.5], extent: [0.44, 1, 1]}
      - {shape: cylinder, axis: x, at: [0.22, 0, 0.5], extent: [0.56, 0.22, 0.22], paint: metal}
  wrench:
    category: tools
    synonyms: [spanner, adjustable wrench]
    size: [[0.2, 0.26], [0.05, 0.07], [0.015, 0.02]]
    mass: [0.2, 0.4]
    friction: 0.8
    colors: [[0.65, 0.65, 0.68], [0.5, 0.52, 0.55]]
    accents: [[0.2, 0.2, 0.22]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.5], extent: [0.7, 0.36, 1]}
      - {shape: cylinder, at: [-0.4, 0, 0.5], extent: [0.2, 0.8, 1]}
      - {shape: cylinder, at: [0.4, 0, 0.5], extent: [0.2, 1, 1]}
  pliers:
    category: tools
    synonyms: [pincers, plier]
    size: [[0.16, 0.22], [0.05, 0.07], [0.015, 0.02]]
    mass: [0.15, 0.3]
    friction: 0.9
    colors: [[0.85, 0.15, 0.1], [0.1, 0.3, 0.75], [0.95, 0.75, 0.1]]
    accents: [[0.6, 0.6, 0.62]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0.32, 0, 0.5], extent: [0.36, 0.4, 1], paint: metal}
      - {shape: box, at: [-0.18, 0.25, 0.5], extent: [0.64, 0.4, 0.9]}
      - {shape: box, at: [-0.18, -0.25, 0.5], extent: [0.64, 0.4, 0.9]}
  tape_measure:
    category: tools
    synonyms: [measuring tape, tape rule]
    size: [[0.065, 0.085], [0.035, 0.045], [0.065, 0.085]]
    mass: [0.2, 0.35]
    friction: 0.9
    colors: [[0.95, 0.75, 0.05], [0.95, 0.45, 0.05], [0.15, 0.15, 0.15]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain, logo]
    parts:
      - {shape: cylinder, axis: y, at: [0, 0, 0.5], extent: [1, 1, 1]}
  power_drill:
    category: tools
    synonyms: [drill, drill driver, cordless drill]
    size: [[0.2, 0.25], [0.07, 0.08], [0.2, 0.24]]
    mass: [1.0, 1.5]
    friction: 0.9
    colors: [[0.9, 0.75, 0.1], [0.1, 0.45, 0.7], [0.8, 0.15, 0.1]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain, logo]
    parts:
      - {shape: box, at: [-0.2, 0, 0.12], extent: [0.6, 1, 0.24], paint: dark}
      - {shape: box, at: [-0.2, 0, 0.45], extent: [0.32, 0.8, 0.42]}
      - {shape: cylinder, axis: x, at: [0.05, 0, 0.8], extent: [0.9, 1, 0.4]}
  flashlight:
    category: tools
    synonyms: [torch, flash light]
    size: [[0.15, 0.22], [0.035, 0.05], [0.035, 0.05]]
    mass: [0.1, 0.3]
    friction: 0.8
    colors: [[0.15, 0.15, 0.15], [0.8, 0.15, 0.1], [0.6, 0.6, 0.62]]
    accents: [[0.9, 0.9, 0.7]]
    patterns: [plain, stripes]
    parts:
      - {shape: cylinder, axis: x, at: [-0.1, 0, 0.5], extent: [0.8, 0.75, 0.75]}
      - {shape: cylinder, axis: x, at: [0.4, 0, 0.5], extent: [0.2, 1, 1], paint: accent}
  paint_brush:
    category: tools
    synonyms: [brush, paintbrush]
    size: [[0.2, 0.26], [0.04, 0.06], [0.015, 0.02]]
    mass: [0.04, 0.1]
    friction: 0.9
    colors: [[0.7, 0.5, 0.3], [0.8, 0.15, 0.1]]
    accents: [[0.2, 0.15, 0.1]]
    patterns: [plain]
    parts:
      - {shape: box, at: [-0.2, 0, 0.5], extent: [0.6, 0.5, 0.8]}
      - {shape: box, at: [0.16, 0, 0.5], extent: [0.12, 1, 1], paint: metal}
      - {shape: box, at: [0.36, 0, 0.5], extent: [0.28, 1, 0.8], paint: accent}
  # --- tech ------------------------------------------------------------------------------
  laptop:
    category: tech
    synonyms: [notebook computer, computer, notebook, pc]
    size: [[0.31, 0.36], [0.21, 0.25], [0.018, 0.028]]
    mass: [1.2, 2.0]
    friction: 0.7
    colors: [[0.75, 0.76, 0.8], [0.15, 0.15, 0.17], [0.3, 0.3, 0.32]]
    accents: [[0.95, 0.95, 0.95]]
    patterns: [plain, logo]
    parts:
      - {shape: box, at: [0, 0, 0.25], extent: [1, 1, 0.5], paint: dark}
      - {shape: box, at: [0, 0, 0.75], extent: [1, 1, 0.5]}
  monitor:
    category: tech
    synonyms: [screen, display, computer screen]
    size: [[0.4, 0.55], [0.14, 0.18], [0.32, 0.42]]
    mass: [2.5, 4.0]
    friction: 0.8
    colors: [[0.12, 0.12, 0.13], [0.85, 0.85, 0.86]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.03], extent: [0.5, 1, 0.06]}
      - {shape: box, at: [0, 0.1, 0.25], extent: [0.1, 0.2, 0.4]}
      - {shape: box, at: [0, 0, 0.66], extent: [1, 0.2, 0.68]}
      - {shape: box, at: [0, -0.11, 0.67], extent: [0.94, 0.02, 0.6], paint: dark, collide: false}
  keyboard:
    category: tech
    synonyms: [computer keyboard, keys]
    size: [[0.42, 0.46], [0.13, 0.16], [0.025, 0.035]]
    mass: [0.5, 0.9]
    friction: 0.8
    colors: [[0.12, 0.12, 0.14], [0.9, 0.9, 0.9]]
    accents: [[0.4, 0.4, 0.42]]
    patterns: [checker]
    parts:
      - {shape: box}
  computer_mouse:
    category: tech
    synonyms: [mouse]
    size: [[0.1, 0.12], [0.06, 0.07], [0.035, 0.042]]
    mass: [0.08, 0.12]
    friction: 0.8
    colors: [[0.92, 0.92, 0.94], [0.12, 0.12, 0.14], [0.6, 0.6, 0.62]]
    accents: [[0.3, 0.3, 0.3]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: dome}
  phone:
    category: tech
    synonyms: [smartphone, mobile phone, cellphone, telephone]
    size: [[0.14, 0.16], [0.068, 0.078], [0.015, 0.018]]  # in a protective case
    mass: [0.15, 0.22]
    friction: 0.7
    colors: [[0.1, 0.1, 0.12], [0.85, 0.85, 0.87], [0.3, 0.35, 0.5]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.4], extent: [1, 1, 0.8]}
      - {shape: box, at: [0, 0, 0.9], extent: [0.92, 0.88, 0.2], paint: dark}
  tablet:
    category: tech
    synonyms: [tablet computer, ipad]
    size: [[0.24, 0.28], [0.17, 0.2], [0.015, 0.02]]  # in a folio cover
    mass: [0.45, 0.7]
    friction: 0.7
    colors: [[0.8, 0.8, 0.82], [0.12, 0.12, 0.14]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.4], extent: [1, 1, 0.8]}
      - {shape: box, at: [0, 0, 0.9], extent: [0.9, 0.86, 0.2], paint: dark}
  remote_control:
    category: tech
    synonyms: [remote, tv remote, clicker]
    size: [[0.15, 0.2], [0.04, 0.055], [0.018, 0.025]]
    mass: [0.08, 0.15]
    friction: 0.8
    colors: [[0.12, 0.12, 0.13], [0.6, 0.6, 0.62]]
    accents: [[0.8, 0.15, 0.1], [0.3, 0.3, 0.32]]
    patterns: [dots]
    parts:
      - {shape: box}
  speaker:
    category: tech
    synonyms: [loudspeaker, bluetooth speaker]
    size: [[0.08, 0.1], [0.08, 0.1], [0.15, 0.19]]
    proportional: true
    mass: [0.4, 0.7]
    friction: 0.8
    colors: [[0.15, 0.15, 0.35], [0.15, 0.15, 0.15], [0.8, 0.3, 0.1]]
    accents: [[0.4, 0.4, 0.42]]
    patterns: [dots, plain]
    parts:
      - {shape: cylinder}
  game_controller:
    category: tech
    synonyms: [gamepad, joystick, controller]
    size: [[0.14, 0.16], [0.09, 0.11], [0.045, 0.06]]
    mass: [0.18, 0.28]
    friction: 0.9
    colors: [[0.12, 0.12, 0.13], [0.9, 0.9, 0.92]]
    accents: [[0.2, 0.4, 0.9], [0.8, 0.15, 0.1]]
    patterns: [dots]
    parts:
      - {shape: box, at: [0, 0.12, 0.4], extent: [0.6, 0.7, 0.8]}
      - {shape: sphere, at: [-0.3, -0.15, 0.5], extent: [0.4, 0.7, 1]}
      - {shape: sphere, at: [0.3, -0.15, 0.5], extent: [0.4, 0.7, 1]}
  headphones:
    category: tech
    synonyms: [headset, earphones]
    size: [[0.17, 0.2], [0.07, 0.09], [0.16, 0.2]]
    mass: [0.2, 0.35]
    friction: 0.9
    colors: [[0.12, 0.12, 0.13], [0.85, 0.85, 0.87], [0.7, 0.15, 0.15]]
    accents: [[0.3, 0.3, 0.32]]
    patterns: [plain]
    parts:
      - {shape: cylinder, axis: x, at: [-0.38, 0, 0.25], extent: [0.24, 1, 0.5]}
      - {shape: cylinder, axis: x, at: [0.38, 0, 0.25], extent: [0.24, 1, 0.5]}
      - {shape: box, at: [0, 0, 0.93], extent: [0.8, 0.4, 0.14], paint: accent}
      - {shape: box, at: [-0.42, 0, 0.7], extent: [0.08, 0.4, 0.5], paint: accent}
      - {shape: box, at: [0.42, 0, 0.7], extent: [0.08, 0.4, 0.5], paint: accent}
  # --- office ----------------------------------------------------------------------------
  stapler:
    category: office
    synonyms: [staple gun, stapling machine]
    size: [[0.14, 0.18], [0.04, 0.055], [0.055, 0.07]]
    mass: [0.2, 0.4]
    friction: 0.8
    colors: [[0.1, 0.1, 0.1], [0.8, 0.1, 0.1], [0.2, 0.3, 0.7]]
    accents: [[0.6, 0.6, 0.62]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.15], extent: [1, 1, 0.3], paint: metal}
      - {shape: box, at: [-0.02, 0, 0.6], extent: [0.96, 0.9, 0.5]}
  book:
    category: office
    synonyms: [novel, notebook, hardcover]
    size: [[0.2, 0.26], [0.14, 0.19], [0.025, 0.05]]
    mass: [0.3, 0.9]
    friction: 0.8
    colors: [[0.7, 0.15, 0.4], [0.15, 0.3, 0.6], [0.2, 0.5, 0.3], [0.9, 0.85, 0.7]]
    accents: [[0.95, 0.9, 0.6], [0.1, 0.1, 0.1]]
    patterns: [label, stripes, logo]
    label: novel
    parts:
      - {shape: box}
      - {shape: box, at: [0.02, 0, 0.5], extent: [0.97, 0.98, 0.86], paint: light, collide: false}
  pen_holder:
    category: office
    synonyms: [pencil cup, pen pot, pencil holder]
    size: [[0.07, 0.09], [0.07, 0.09], [0.09, 0.12]]
    proportional: true
    mass: [0.15, 0.3]
    friction: 0.8
    colors: [[0.2, 0.6, 0.25], [0.15, 0.15, 0.15], [0.7, 0.7, 0.72]]
    accents: [[0.95, 0.95, 0.95]]
    patterns: [plain, dots]
    parts:
      - {shape: revolve, profile: mug}
  tape_dispenser:
    category: office
    synonyms: [sellotape dispenser, tape holder]
    size: [[0.12, 0.16], [0.05, 0.065], [0.06, 0.08]]
    mass: [0.3, 0.5]
    friction: 0.9
    colors: [[0.15, 0.35, 0.8], [0.1, 0.1, 0.1], [0.8, 0.2, 0.2]]
    accents: [[0.85, 0.85, 0.8]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0, 0, 0.25], extent: [1, 1, 0.5]}
      - {shape: cylinder, axis: y, at: [-0.1, 0, 0.62], extent: [0.6, 0.5, 0.76], paint: accent}
  notepad:
    category: office
    synonyms: [notebook, writing pad, jotter]
    size: [[0.15, 0.22], [0.1, 0.15], [0.015, 0.025]]
    mass: [0.05, 0.2]
    friction: 0.8
    colors: [[0.95, 0.9, 0.4], [0.95, 0.95, 0.95], [0.6, 0.8, 0.95]]
    accents: [[0.3, 0.4, 0.8]]
    patterns: [stripes]
    parts:
      - {shape: box}
  scissors:
    category: office
    synonyms: [shears, pair of scissors]
    size: [[0.16, 0.21], [0.06, 0.08], [0.015, 0.018]]
    mass: [0.05, 0.12]
    friction: 0.8
    colors: [[0.85, 0.15, 0.1], [0.1, 0.3, 0.8], [0.1, 0.1, 0.1]]
    accents: [[0.7, 0.7, 0.72]]
    patterns: [plain]
    parts:
      - {shape: box, at: [0.22, 0, 0.5], extent: [0.56, 0.3, 0.6], paint: metal}
      - {shape: cylinder, at: [-0.3, 0.24, 0.5], extent: [0.36, 0.5, 1]}
      - {shape: cylinder, at: [-0.3, -0.24, 0.5], extent: [0.36, 0.5, 1]}
  calculator:
    category: office
    synonyms: [pocket calculator, adding machine]
    size: [[0.14, 0.18], [0.08, 0.1], [0.016, 0.024]]
    mass: [0.1, 0.2]
    friction: 0.8
    colors: [[0.2, 0.2, 0.22], [0.85, 0.85, 0.86]]
    accents: [[0.6, 0.6, 0.62]]
    patterns: [checker]
    parts:
      - {shape: box}
  ring_binder:
    category: office
    synonyms: [binder, folder, file]
    size: [[0.28, 0.32], [0.25, 0.28], [0.04, 0.07]]
    mass: [0.3, 0.7]
    friction: 0.8
    colors: [[0.15, 0.3, 0.7], [0.1, 0.1, 0.1], [0.8, 0.15, 0.1], [0.2, 0.55, 0.3]]
    accents: [[0.95, 0.95, 0.95]]
    patterns: [label, plain]
    label: file
    parts:
      - {shape: box}
  # --- toys ------------------------------------------------------------------------------
  ball:
    category: toys
    synonyms: [toy ball, rubber ball]
    size: [[0.06, 0.09], [0.06, 0.09], [0.06, 0.09]]
    proportional: true
    mass: [0.05, 0.15]
    friction: 0.9
    colors: [[0.9, 0.15, 0.15], [0.2, 0.4, 0.9], [0.95, 0.8, 0.1], [0.2, 0.7, 0.3]]
    accents: [[0.95, 0.95, 0.95], [0.1, 0.1, 0.1]]
    patterns: [stripes, plain, dots]
    parts:
      - {shape: sphere}
  toy_car:
    category: toys
    synonyms: [car, toy vehicle, model car]
    size: [[0.11, 0.15], [0.05, 0.07], [0.045, 0.06]]
    mass: [0.1, 0.25]
    friction: 0.9
    colors: [[0.15, 0.3, 0.9], [0.9, 0.15, 0.1], [0.95, 0.8, 0.1], [0.2, 0.6, 0.3]]
    accents: [[0.8, 0.9, 0.95]]
    patterns: [plain, stripes]
    parts:
      - {shape: box, at: [0, 0, 0.45], extent: [1, 0.9, 0.5]}
      - {shape: box, at: [-0.05, 0, 0.85], extent: [0.5, 0.8, 0.3], paint: accent}
      - {shape: cylinder, axis: y, at: [-0.3, 0, 0.2], extent: [0.26, 1, 0.4], paint: dark}
      - {shape: cylinder, axis: y, at: [0.3, 0, 0.2], extent: [0.26, 1, 0.4], paint: dark}
  teddy_bear:
    category: toys
    synonyms: [plush, stuffed animal, teddy, soft toy]
    size: [[0.13, 0.17], [0.1, 0.13], [0.19, 0.24]]
    mass: [0.2, 0.4]
    friction: 1.0
    colors: [[0.55, 0.35, 0.2], [0.85, 0.75, 0.6], [0.95, 0.95, 0.95]]
    accents: [[0.2, 0.12, 0.08]]
    patterns: [plain]
    parts:
      - {shape: sphere, at: [0, 0, 0.3], extent: [0.9, 1, 0.6]}
      - {shape: sphere, at: [0, 0, 0.76], extent: [0.6, 0.75, 0.44]}
      - {shape: sphere, at: [-0.26, 0, 0.97], extent: [0.2, 0.2, 0.06], collide: false}
      - {shape: sphere, at: [0.26, 0, 0.97], extent: [0.2, 0.2, 0.06], collide: false}
  toy_blocks:
    category: toys
    synonyms: [building blocks, toy bricks, blocks]
    size: [[0.06, 0.08], [0.06, 0.08], [0.06, 0.08]]
    proportional: true
    mass: [0.05, 0.15]
    friction: 0.9
    colors: [[0.3, 0.8, 0.3], [0.9, 0.2, 0.2], [0.2, 0.4, 0.9], [0.95, 0.8, 0.1]]
    accents: [[0.95, 0.95, 0.95]]
    patterns: [label, checker]
    label: abc
    parts:
      - {shape: box}
  rubber_duck:
    category: toys
    synonyms: [duck, bath duck, rubber duckie]
    size: [[0.09, 0.11], [0.07, 0.085], [0.08, 0.1]]
    mass: [0.03, 0.08]
    friction: 0.9
    colors: [[0.98, 0.85, 0.1]]
    accents: [[0.95, 0.5, 0.05]]
    patterns: [plain]
    parts:
      - {shape: sphere, at: [-0.1, 0, 0.3], extent: [0.8, 1, 0.6]}
      - {shape: sphere, at: [0.18, 0, 0.75], extent: [0.46, 0.6, 0.5]}
      - {shape: capsule, axis: x, at: [0.42, 0, 0.72], extent: [0.16, 0.2, 0.1], paint: accent, collide: false}
  toy_robot:
    category: toys
    synonyms: [robot, action figure]
    size: [[0.08, 0.1], [0.05, 0.065], [0.15, 0.2]]
    mass: [0.1, 0.3]
    friction: 0.9
    colors: [[0.6, 0.6, 0.65], [0.2, 0.4, 0.8], [0.85, 0.15, 0.1]]
    accents: [[0.95, 0.8, 0.1]]
    patterns: [plain, logo]
    parts:
      - {shape: box, at: [0, 0, 0.2], extent: [0.7, 0.8, 0.4], paint: dark}
      - {shape: box, at: [0, 0, 0.58], extent: [1, 1, 0.36]}
      - {shape: box, at: [0, 0, 0.88], extent: [0.6, 0.7, 0.24], paint: accent}
  spinning_top:
    category: toys
    synonyms: [top, whirligig]
    size: [[0.06, 0.08], [0.06, 0.08], [0.06, 0.09]]
    proportional: true
    mass: [0.03, 0.08]
    friction: 0.9
    colors: [[0.9, 0.2, 0.2], [0.2, 0.5, 0.9], [0.3, 0.7, 0.3]]
    accents: [[0.95, 0.85, 0.2]]
    patterns: [stripes]
    parts:
      - {shape: revolve, profile: spinning_top}
  dice:
    category: toys
    synonyms: [die, game die]
    size: [[0.045, 0.06], [0.045, 0.06], [0.045, 0.06]]  # foam dice
    proportional: true
    mass: [0.01, 0.04]
    friction: 0.9
    colors: [[0.95, 0.95, 0.95], [0.85, 0.15, 0.1]]
    accents: [[0.1, 0.1, 0.1], [0.95, 0.95, 0.95]]
    patterns: [dots]
    parts:
      - {shape: box}
  # --- bathroom --------------------------------------------------------------------------
  shampoo_bottle:
    category: bathroom
    synonyms: [shampoo, conditioner, hair wash]
    size: [[0.065, 0.08], [0.045, 0.055], [0.18, 0.23]]
    mass: [0.3, 0.5]
    friction: 0.6
    colors: [[0.3, 0.6, 0.85], [0.9, 0.4, 0.6], [0.95, 0.95, 0.92], [0.4, 0.75, 0.4]]
    accents: [[0.1, 0.1, 0.1], [0.95, 0.95, 0.95]]
    patterns: [label]
    label: shampoo
    parts:
      - {shape: revolve, profile: slim_bottle}
  soap_bar:
    category: bathroom
    synonyms: [soap, bar of soap]
    size: [[0.08, 0.1], [0.05, 0.065], [0.025, 0.035]]
    mass: [0.08, 0.15]
    friction: 0.5
    colors: [[0.95, 0.9, 0.8], [0.7, 0.85, 0.95], [0.95, 0.75, 0.8]]
    accents: [[0.8, 0.8, 0.8]]
    patterns: [plain, logo]
    parts:
      - {shape: revolve, profile: dome}
  toothbrush_cup:
    category: bathroom
    synonyms: [toothbrush holder, tooth mug, rinse cup]
    size: [[0.07, 0.085], [0.07, 0.085], [0.1, 0.13]]
    proportional: true
    mass: [0.1, 0.25]
    friction: 0.8
    colors: [[0.95, 0.95, 0.95], [0.5, 0.75, 0.9], [0.6, 0.85, 0.6]]
    accents: [[0.2, 0.5, 0.8]]
    patterns: [plain, dots]
    parts:
      - {shape: revolve, profile: glass}
  toothpaste:
    category: bathroom
    synonyms: [toothpaste tube, dental cream]
    size: [[0.16, 0.2], [0.04, 0.05], [0.028, 0.035]]
    mass: [0.08, 0.15]
    friction: 0.7
    colors: [[0.95, 0.95, 0.95], [0.2, 0.4, 0.85]]
    accents: [[0.85, 0.15, 0.1], [0.1, 0.5, 0.8]]
    patterns: [label, stripes]
    label: white
    parts:
      - {shape: box, at: [-0.06, 0, 0.5], extent: [0.88, 1, 1]}
      - {shape: cylinder, axis: x, at: [0.44, 0, 0.5], extent: [0.12, 0.6, 0.8], paint: accent}
  towel:
    category: bathroom
    synonyms: [hand towel, bath towel, washcloth]
    size: [[0.25, 0.32], [0.15, 0.2], [0.04, 0.07]]
    mass: [0.2, 0.4]
    friction: 1.0
    colors: [[0.95, 0.95, 0.95], [0.4, 0.6, 0.85], [0.85, 0.4, 0.5], [0.5, 0.75, 0.5]]
    accents: [[0.8, 0.8, 0.8], [0.2, 0.3, 0.6]]
    patterns: [stripes, plain]
    parts:
      - {shape: box}
  hairbrush:
    category: bathroom
    synonyms: [brush, hair brush, comb]
    size: [[0.2, 0.24], [0.06, 0.08], [0.03, 0.045]]
    mass: [0.08, 0.15]
    friction: 0.9
    colors: [[0.15, 0.15, 0.15], [0.55, 0.35, 0.2], [0.85, 0.4, 0.6]]
    accents: [[0.2, 0.2, 0.2]]
    patterns: [plain]
    parts:
      - {shape: box, at: [-0.25, 0, 0.3], extent: [0.5, 0.5, 0.6]}
      - {shape: box, at: [0.25, 0, 0.35], extent: [0.5, 1, 0.7]}
      - {shape: box, at: [0.25, 0, 0.85], extent: [0.44, 0.9, 0.3], paint: accent, collide: false}
  tissue_box:
    category: bathroom
    synonyms: [tissues, kleenex, tissue paper]
    size: [[0.2, 0.24], [0.075, 0.085], [0.08, 0.11]]
    mass: [0.1, 0.25]
    friction: 0.8
    colors: [[0.95, 0.95, 0.92], [0.6, 0.8, 0.9], [0.9, 0.75, 0.8]]
    accents: [[0.3, 0.5, 0.7], [0.6, 0.3, 0.4]]
    patterns: [dots, stripes, logo]
    parts:
      - {shape: box, at: [0, 0, 0.46], extent: [1, 1, 0.92]}
      - {shape: box, at: [0, 0, 0.96], extent: [0.3, 0.3, 0.08], paint: light, collide: false}
  # --- bedroom ---------------------------------------------------------------------------
  alarm_clock:
    category: bedroom
    synonyms: [clock, alarm]
    size: [[0.1, 0.14], [0.05, 0.07], [0.1, 0.14]]
    mass: [0.15, 0.35]
    friction: 0.9
    colors: [[0.85, 0.15, 0.1], [0.95, 0.95, 0.92], [0.15, 0.15, 0.15]]
    accents: [[0.1, 0.1, 0.1]]
    patterns: [plain]
    parts:
      - {shape: cylinder, axis: y, at: [0, 0, 0.48], extent: [1, 1, 0.96]}
      - {shape: cylinder, axis: y, at: [0, -0.46, 0.48], extent: [0.8, 0.1, 0.77], paint: light, collide: false}
  table_lamp:
    category: bedroom
    synonyms: [lamp, bedside lamp, reading lamp, light]
    size: [[0.2, 0.26], [0.2, 0.26], [0.3, 0.42]]
    proportional: true
    mass: [0.8, 1.5]
    friction: 0.8
    colors: [[0.95, 0.9, 0.75], [0.85, 0.85, 0.86], [0.4, 0.55, 0.7]]
    accents: [[0.3, 0.3, 0.32], [0.6, 0.45, 0.2]]
    patterns: [plain]
    parts:
      - {shape: cylinder, at: [0, 0, 0.03], extent: [0.6, 0.6, 0.06], paint: accent}
      - {shape: cylinder, at: [0, 0, 0.3], extent: [0.08, 0.08, 0.5], paint: accent}
      - {shape: revolve, profile: cone, at: [0, 0, 0.75], extent: [1, 1, 0.5]}
  picture_frame:
    category: bedroom
    synonyms: [photo frame, frame, photograph]
    size: [[0.15, 0.22], [0.06, 0.08], [0.12, 0.18]]
    mass: [0.2, 0.5]
    friction: 0.9
    colors: [[0.55, 0.35, 0.2], [0.1, 0.1, 0.1], [0.85, 0.8, 0.7]]
    accents: [[0.4, 0.6, 0.8], [0.7, 0.5, 0.4]]
    patterns: [grain, plain]
    parts:
      - {shape: box, at: [0, -0.2, 0.5], extent: [1, 0.3, 1]}
      - {shape: box, at: [0, -0.36, 0.5], extent: [0.8, 0.02, 0.8], paint: accent, collide: false}
      - {shape: box, at: [0, 0.2, 0.2], extent: [0.6, 0.6, 0.4], paint: dark}
  jewelry_box:
    category: bedroom
    synonyms: [jewellery box, trinket box, casket]
    size: [[0.14, 0.2], [0.09, 0.13], [0.06, 0.09]]
    mass: [0.2, 0.5]
    friction: 0.8
    colors: [[0.5, 0.15, 0.25], [0.55, 0.35, 0.2], [0.15, 0.15, 0.3]]
    accents: [[0.85, 0.7, 0.3]]
    patterns: [plain, stripes]
    parts:
      - {shape: box, at: [0, 0, 0.4], extent: [1, 1, 0.8]}
      - {shape: box, at: [0, 0, 0.9], extent: [1, 1, 0.2], paint: accent}
  perfume:
    category: bedroom
    synonyms: [perfume bottle, cologne, fragrance, scent]
    size: [[0.05, 0.07], [0.05, 0.07], [0.09, 0.13]]
    proportional: true
    mass: [0.1, 0.25]
    friction: 0.6
    colors: [[0.9, 0.7, 0.8], [0.75, 0.85, 0.9], [0.95, 0.85, 0.5]]
    accents: [[0.85, 0.7, 0.3]]
    patterns: [plain]
    parts:
      - {shape: revolve, profile: pump_bottle}
  glasses_case:
    category: bedroom
    synonyms: [spectacle case, eyeglass case, sunglasses case]
    size: [[0.15, 0.17], [0.055, 0.065], [0.035, 0.045]]
    mass: [0.05, 0.12]
    friction: 0.8
    colors: [[0.15, 0.15, 0.15], [0.55, 0.3, 0.2], [0.3, 0.4, 0.6]]
    accents: [[0.7, 0.7, 0.72]]
    patterns: [plain]
    parts:
      - {shape: capsule, axis: x}
  candle:
    category: bedroom
    synonyms: [scented candle, pillar candle, wax candle]
    size: [[0.06, 0.09], [0.06, 0.09], [0.08, 0.15]]
    proportional: true
    mass: [0.2, 0.5]
    friction: 0.8
    colors: [[0.95, 0.93, 0.85], [0.9, 0.4, 0.4], [0.6, 0.5, 0.8]]
    accents: [[0.15, 0.15, 0.15]]
    patterns: [plain]
    parts:
      - {shape: cylinder, at: [0, 0, 0.47], extent: [1, 1, 0.94]}
      - {shape: cylinder, at: [0, 0, 0.97], extent: [0.06, 0.06, 0.06], paint: dark, collide: false}
  vase:
    category: bedroom
    synonyms: [flower vase, urn]
    size: [[0.1, 0.14], [0.1, 0.14], [0.18, 0.26]]
    proportional: true
    mass: [0.4, 0.9]
    friction: 0.8
    colors: [[0.3, 0.5, 0.7], [0.9, 0.9, 0.88], [0.7, 0.35, 0.2]]
    accents: [[0.95, 0.85, 0.3], [0.1, 0.1, 0.1]]
    patterns: [plain, stripes, dots]
    parts:
      - {shape: revolve, profile: vase}
