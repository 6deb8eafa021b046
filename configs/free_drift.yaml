# D1 free drift (VERIFICATION.md): one 2 m thick element under a uniform 10 m/s eastward
# wind, no current, Coriolis on an f-plane at 80 N, no contacts, no thermodynamics.
#
# What it shows: the ice spins up within hours (inertial oscillation damped by the ocean
# drag) and then drifts at the analytic steady state of PHYSICS §3:
#   |tau_a| = |v| sqrt((rho_w C_w |v|)^2 + (rho_i h f)^2),
#   turning angle atan(rho_i h f / (rho_w C_w |v|)) to the right of the wind,
# here |v| = 0.1630 m/s (1.6 % of the wind speed), 16.0 degrees to the right.
# What to look at: the element's velocity after day 1 (output element snapshots, or the
# history's siu/siv); the work-precision sweep (scripts/work_precision.sh) shows the error
# against the exact answer for sub-steps from 1 minute to 6 hours.
# The box is periodic, so the element drifts through its sides.
run:
  name: "D1 free drift: one element, uniform wind, Coriolis"
  duration: 5 day
  coupling_interval: 1 hour

grid: {nx: 10, ny: 10, dx: 20 km, dy: 20 km}
domain: {periodic_x: true, periodic_y: true}

packing:
  kind: file
  file: elements/one_element.txt

thermo: {model: none}
contact: {model: none}

forcing:
  wind: {kind: uniform, u: 10 m/s, v: 0 m/s}

dynamics:
  coriolis: f_plane
  latitude: 80
  max_substep: 600 s        # the implicit drag/Coriolis kick is stable at any sub-step

io:
  output_dir: output/free_drift
  history: {interval: 6 hour}
  elements: {enabled: true, interval: 6 hour}
