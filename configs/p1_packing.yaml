# P1 through `floes run`: the unbonded hooke packing of ../shared/peers/lammps (VERIFICATION.md
# P1), the LAMMPS benchmark's discs, contact law, time step and neighbour skin, run by the floes
# Model, so that the parallel efficiency is measured on the very problem LAMMPS runs
# (scripts/bench_mpi.sh --scene p1; docs/results/mpi.md).
#
# Make the element file first (10k; RX RY = 5 2 for 100k, 10 10 for 1M, as in.bench's
# replicate), from the data file the peer's in.prep writes:
#   /usr/bin/python3 scripts/p1_packing.py data.jammed 1 1 configs/elements/p1_packing.txt
# It prints the periodic box; the grid below is the 10k box (95.72 m), for RX x RY copies set
# grid.nx = 10 RX, grid.ny = 10 RY and packing.file.
#
# LAMMPS units "lj" are read as SI: d ~ 1 m, m ~ 1 kg. The element file gives every disc the
# area pi r^2 and the thickness that makes floes' mass rho_i A h LAMMPS's rho 4/3 pi r^3
# (ice.h_min_mass 0: no thickness floor on the mass); I = m r^2 / 2 (LAMMPS nve/sphere disc).
# Contacts: gran/hooke/history 1e5 NULL 50 NULL 0.3 1 = kn 1e5 N/m, kt 2/7 kn, gamma_n 50 s-1,
# gamma_t gamma_n / 2, mu 0.3, tangential damping on. Time step 1.4e-4 s (dynamics.max_substep;
# the stable step 0.5 sqrt(m_red / kn) ~ 1e-3 s does not limit it). Skin 0.3 m = 0.3 / 0.55 of
# the largest radius, rebuilt when a disc moved more than skin / 2 (LAMMPS: every 1 check yes).
# Nothing else acts: no wind, ocean, Coriolis, tilt or thermodynamics. run.duration is
# steps x 1.4e-4 s (300 steps: 0.042 s), one coupling interval.
run:
  name: "P1 hooke packing (the LAMMPS peer's)"
  duration: 0.42 s
  coupling_interval: 0.42 s

domain: {periodic_x: true, periodic_y: true}

grid: {nx: 10, ny: 10, dx: 9.5723448396776007 m, dy: 9.5723448396776007 m, land: none}

coast: {enabled: false}

packing:
  kind: file
  file: elements/p1_packing.txt

ice: {thickness: 1 m, snow_depth: 0 m, h_min_mass: 0 m}

thermo: {model: none}

forcing:
  wind: {kind: none}
  ocean: {kind: none}

contact:
  model: hooke
  hooke: {kn: 1e5, kt: -1, gamma_n: 50, gamma_t: -1, mu: 0.3}

dynamics:
  coriolis: none
  tilt: none
  ocean_drag: false
  max_substep: 1.4e-4 s
  cfl: 0.5
  skin_fraction: 0.5454545454545454

io:
  history: {enabled: false}
  elements: {enabled: false}

restart: {at_end: false}
