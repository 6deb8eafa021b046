# D5-like cantilever of bonded discs under a uniform load (VERIFICATION.md D5), `hopkins`.
#
# A strip of 3 rows x 21 discs (r = 50 m, 1 m ice, hexagonal lattice, 2.1 km long, ~190 m
# deep) with its first two columns fixed (the clamped root), bonded between touching discs
# (no failure). A uniform 20 m/s wind across the strip (+y) loads every element with
# tau_a A: a uniformly distributed load q = tau_a x (strip area / length) on a cantilever,
# whose Euler-Bernoulli tip deflection is q l^4 / (8 E I) with the lattice's calibrated
# bending stiffness (docs/science-bonds.md; the tip-load D5 test is in tests/physics/bonded).
# No ocean drag (the load is the wind alone), no Coriolis.
# What to look at: element snapshots of y along the strip: a cantilever shape growing like
# x^2 (6 l^2 - 4 l x + x^2) from the root. Measured through Model::advance: the tip
# swings between 0.04 and 0.38 m about ~0.2 m, i.e. the undamped response to a suddenly
# applied load (0 to twice the static deflection); the rough estimate q l^4 / (8 E h I'),
# I' = b^3 / 12 with b ~ 260 m, l = 2 km, q = tau_a b, is 0.22 m. The bond damping
# (zeta_b, on the relative velocity at the bond centres) barely damps this bending mode.
run:
  name: "D5 cantilever of bonded discs under a uniform wind load"
  duration: 20 min
  coupling_interval: 1 min

grid: {nx: 22, ny: 22, dx: 100 m, dy: 100 m}

packing:
  kind: file
  file: elements/cantilever.txt

thermo: {model: none}

forcing:
  wind: {kind: uniform, u: 0 m/s, v: 20 m/s}

contact:
  model: hopkins
  hopkins:
    initial_bonds: gap
    bond_gap: 0.01
    E: 1e9 Pa
    nu: 0.3
    zeta_b: 0.5
    failure: false

dynamics:
  coriolis: none
  ocean_drag: false
  cfl: 0.15

io:
  output_dir: output/cantilever
  history: {interval: 1 min}
  elements: {enabled: true, interval: 1 min}
