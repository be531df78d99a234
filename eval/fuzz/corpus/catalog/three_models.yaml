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
