# D8-like biaxial compression of a hexagonal disc packing between rigid walls
# (VERIFICATION.md D8), `hooke` contact with friction mu = 0.22.
#
# A 1 km x 1 km box holds a hexagonal lattice of 105 discs (r = 50 m, 1 m ice; rows along
# x, so contacts at 0 and +-60 degrees to x). The left and right walls stay fixed (they
# confine, sigma_3 along x); the top wall moves down at 1 cm/s (sigma_1 along y,
# perpendicular to the rows). The lattice is centred, so the wall first carries the pack
# across the 17 m gaps at top and bottom (~57 min); then it is compressed: the top-wall
# reaction grows and the side walls take the lateral push. For a constant confining stress
# the frictional lattice yields at sigma_1 / sigma_3 = tan(60) tan(60 + atan(0.22)) = 5.46
# (D8, asserted in tests/physics/bonded). Here the side walls are fixed rather than held
# at a constant stress, and the ratio of the wall reactions (top / side, equal wall
# lengths) stays below that peak: measured through Model::advance 4.68 at 1 h, 4.42 at
# 2 h (top reaction 4.2e9 N) — the pack locks elastically instead of sliding.
# What to look at: the wall reactions over time (Model::walls(), force_x / force_y), and
# the element snapshots when the lattice yields. No drag, no Coriolis, no wind.
run:
  name: "D8 biaxial compression of a hexagonal packing"
  duration: 2 hour
  coupling_interval: 1 min

grid: {nx: 10, ny: 10, dx: 100 m, dy: 100 m}

packing:
  kind: hexagonal
  radius: 50 m

ice: {thickness: 1 m}

walls:
  left: {enabled: true}
  right: {enabled: true}
  bottom: {enabled: true}
  top: {enabled: true, velocity: 0.01 m/s}
  kn: 1e8 N/m
  damping_ratio: 0.5
  mu: 0

thermo: {model: none}

contact:
  model: hooke
  hooke:
    kn: 1e8 N/m
    damping_ratio: 0.5
    mu: 0.22

dynamics:
  coriolis: none
  ocean_drag: false
  cfl: 0.15

io:
  output_dir: output/biaxial_hex
  history: {interval: 5 min}
  elements: {enabled: true, interval: 5 min}
