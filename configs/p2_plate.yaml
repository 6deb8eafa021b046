# P2: DEMSI's bonded Hopkins plate under wind (VERIFICATION.md P2; ../shared/peers/demsi/README.md).
#
# Make the element file first (57 rings: 9,919 discs; 182 rings: 99,919):
#   /usr/bin/python3 scripts/p2_plate.py 57 configs/elements/p2_plate_57.txt
# It prints the box the plate needs ("domain Lx Ly"); the grid below fits 57 rings (1,250 km x
# 1,097 km); for 182 rings (3,750 km x 3,262 km) set grid.nx=188 grid.ny=164 and packing.file
# (scripts/bench_p2_mpi.sh does this).
#
# The plate: equal discs R = 5 km on a triangular lattice (spacing 2R, touching), ice 1 m,
# the bottom flat row fixed (the coast), bonded between nearest neighbours only
# (initial_bonds: gap; the next neighbours are 2 sqrt(3) R apart, a gap of 1.46 R), bond width
# L = 2R (the gap rule's 2 min(r_i, r_j), DEMSI's L), bond thickness min(h_i, h_j) = 1 m,
# k_n = E h_b / l0, k_s = G h_b / l0 (calibration: direct, DEMSI's bond stiffnesses), strengths
# 1e12 Pa (failure checked every sub-step, nothing breaks), bond damping 0.1 of critical.
#
# Wind: DEMSI pushes every mobile disc with tau pi R^2, tau = 0.156 Pa toward (0.447, -0.894).
# floes applies tau_a = rho_air C_a |U| U over the element's ice area A. The element file gives
# every element A = pi R^2 (column `area`), so tau_a = tau and the force is tau pi R^2:
# |U| = sqrt(tau / (rho_air C_a)) = sqrt(0.156 / (1.3 x 1.2e-3)) = 10 m/s, U = 10 (0.447, -0.894).
# (Without the area column, the interior cells' area would be 2 sqrt(3) R^2 and tau_a would have
# to be tau pi / (2 sqrt(3)) = 0.9069 tau, |U| = 9.523 m/s; the rim cells, clipped by the
# domain, would get other areas.) With A = pi R^2 the mass is rho_i pi R^2 h with floes'
# rho_i = 917 kg m-3 (DEMSI: 900), 1.9 % heavier.
#
# Time step: dynamics.max_substep 0.4 s (DEMSI's dt); the stable step C_dt sqrt(m_red / k_n L)
# = 0.3 x sqrt(3.6e10 / 1e9) = 1.8 s does not limit it (the run summary's sub-step count is
# run.duration / 0.4 s). 22,000 steps at 9,919 discs: run.duration 8800 s; 2,500 steps at
# 99,919: 1000 s (one coupling interval, no thermodynamics, no output).
run:
  name: "P2 bonded Hopkins plate under wind (DEMSI's scene)"
  duration: 8800 s
  coupling_interval: 8800 s

grid: {nx: 63, ny: 55, dx: 20 km, dy: 20 km, land: none}

coast: {enabled: false}

packing:
  kind: file
  file: elements/p2_plate_57.txt

ice: {thickness: 1 m, snow_depth: 0 m}

thermo: {model: none}

forcing:
  wind: {kind: uniform, u: 4.47 m/s, v: -8.94 m/s}
  ocean: {kind: none}

contact:
  model: hopkins
  hopkins:
    initial_bonds: gap
    bond_gap: 0.01
    calibration: direct
    E: 1e9 Pa
    nu: 0.3
    zeta_b: 0.1
    sigma_t0: 1e12 Pa
    sigma_c0: 1e12 Pa
    failure: true

dynamics:
  coriolis: none
  tilt: none
  ocean_drag: false
  max_substep: 0.4 s
  cfl: 0.3
  skin_fraction: 0.1   # Verlet skin 0.1 R = 500 m, DEMSI's neighbour skin

io:
  history: {enabled: false}
  elements: {enabled: false}

restart: {at_end: false}
