# D10 box test with a moving cyclone (Mehlmann et al. 2021, JAMES, "Simulating linear
# kinematic features in viscous-plastic sea ice models on quadrilateral and triangular
# grids"; VERIFICATION.md D10), as a discrete-element scene.
#
# A closed 512 km x 512 km box (four fixed walls) full of ice, concentration 1, initial
# thickness h = 0.3 + 0.005 (sin(0.06 x) + sin(0.03 y)) m (x, y in km) sampled at the
# centres of 4636 discs of radius 4 km (hexagonal lattice; the element file is made by
# scripts/wp_box_cyclone_elements.py, --radius gives the finer and coarser variants).
# Ocean: the box test's steady gyre u = 0.01 (2y/L - 1), v = 0.01 (1 - 2x/L) m/s.
# Wind: a cyclone whose centre starts at the box centre and moves diagonally at
# 51.2 km/day in x and y, u = -30 s (cos 72 x' + sin 72 y'), v = -30 s (-sin 72 x' +
# cos 72 y'), s = 1e-5 exp(-r / 100 km) (peak ~11 m/s at 100 km from the centre).
# Coriolis f = 1.46e-4 s-1 (f-plane at 90 N, as in the box test), quadratic air and ocean
# drag (rho_a C_a = 1.3 x 1.2e-3, rho_w C_w = 1026 x 5.5e-3), no thermodynamics, 2 days.
# Contacts: hooke with friction; there are no bonds here, so the pack has no tensile
# strength (Mehlmann's VP rheology has some), and linear kinematic features appear as
# sliding and opening lines between elements.
#
# What to look at: sispeed, sidivvel and siconc on the 8 km history grid after 1 and 2
# days (the convergence ahead of the cyclone track and the leads behind it), and the wall
# reactions. Deformation statistics of the 6-hourly records (strain-rate invariants of
# siu, siv; mean total deformation, LKF area fraction above 0.1 day-1, PDF tail exponent):
#   scripts/deformation_stats.py history output/box_cyclone/floes_history.nc [--record N]
# Work-precision against the finest run (element radius and cfl sweeps, errors of siconc,
# sivol and of the deformation statistics): docs/results/wp_README.md, D10.
run:
  name: "D10 box test with a moving cyclone (Mehlmann et al. 2021)"
  duration: 2 day
  coupling_interval: 1 hour

grid: {nx: 64, ny: 64, dx: 8 km, dy: 8 km}

packing:
  kind: file
  file: elements/box_cyclone_r4km.txt

walls:
  left: {enabled: true}
  right: {enabled: true}
  bottom: {enabled: true}
  top: {enabled: true}
  kn: 1e7 N/m
  damping_ratio: 0.5
  mu: 0.5

thermo: {model: none}

forcing:
  wind:
    kind: cyclone
    center: [256 km, 256 km]
    center_velocity: [51.2 km/day, 51.2 km/day]
    speed_scale: 30 m/s
    s0: 1e-5 1/m
    decay_radius: 100 km
    convergence_angle: 72
  ocean:
    kind: gyre
    gyre_speed: 0.01 m/s

dynamics:
  coriolis: f_plane
  latitude: 90               # f = 2 Omega = 1.458e-4 s-1
  tilt: none                 # the box test has no sea-surface tilt term
  cfl: 0.15

contact:
  model: hooke
  hooke:
    kn: 1e7 N/m
    damping_ratio: 0.5
    mu: 0.5

io:
  output_dir: output/box_cyclone
  history: {interval: 6 hour}
