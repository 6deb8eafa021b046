# D9-like ridging scene (VERIFICATION.md): two bonded plates pushed together ridge where
# they meet (PHYSICS §5), with the `hopkins` contact model.
#
# Plate A (8 x 6 discs of 50 m radius, 1 m ice) lies against the left wall; plate B (2 m
# ice, 0.1 m snow) is 5 m to its right, 45 m from the fixed right wall. The left wall moves
# in at 0.1 m/s for 20 minutes (120 m of closure). Bonds inside each plate (by gap: discs
# closer than bond_gap r) do not fail here, so the plates stay whole and every bit of the
# closure beyond the gaps becomes plastic overlap of the unbonded contacts between the
# plates, turned into thickness: P_r = c_r h_r caps the contact force, the elements along
# the join lose area and gain thickness.
# What to look at: ice and snow volume (conserved to round-off: ridging never changes them),
# the thickness of the elements along the join growing while their areas shrink (sum
# A_new dh = -sum h_old dA), and the wall reactions. The wall carries plate A across the
# gaps with almost no force; from t ~ 500 s, when plate B reaches the right wall, the
# reaction jumps to a plateau (~4.5e7 N) set by the ridging strength along the join.
# Measured through Model::advance: volumes unchanged (0 relative), mobile ice area -4.8 %
# after 20 min, the thickest element 2.86 m (from 2 m).
# No drag, no Coriolis, no wind, no thermodynamics.
run:
  name: "D9 ridging: two bonded plates pushed together"
  duration: 20 min
  coupling_interval: 1 min

grid: {nx: 17, ny: 6, dx: 100 m, dy: 100 m}

packing:
  kind: file
  file: elements/ridging_plates.txt

walls:
  left: {enabled: true, velocity: 0.1 m/s}
  right: {enabled: true}
  bottom: {enabled: true}
  top: {enabled: true}
  kn: 1e9 N/m
  damping_ratio: 0.5

thermo: {model: none}

contact:
  model: hopkins
  hopkins:
    initial_bonds: gap
    bond_gap: 0.01
    E: 1e9 Pa
    nu: 0.3
    failure: false
    c_r: 2.6e4 N/m2
    mu: 0.3

dynamics:
  coriolis: none
  ocean_drag: false
  cfl: 0.15

io:
  output_dir: output/ridging_plates
  history: {interval: 1 min}
  elements: {enabled: true, interval: 1 min}
