# D2 two-disc head-on collision (VERIFICATION.md) with the `hooke` contact.
#
# Two equal discs (r = 1 km, h = 1 m, m = 2.88e9 kg) approach at 0.5 m/s each and collide
# after 100 s. No drag, no Coriolis, no thermodynamics: in contact the normal motion is a
# damped linear oscillator of reduced mass m_red = m/2, so
#   restitution   e   = exp(-zeta pi / sqrt(1 - zeta^2))         = 0.3723 for zeta = 0.3
#   contact time  t_c = pi / sqrt(kn / m_red (1 - zeta^2))       = 12.5 s for kn = 1e8 N/m
# What to look at: the element velocities after the collision (exact +-0.1862 m/s; this
# run at cfl 0.1 gives +-0.1909, e 2.5 % high), total momentum (zero to round-off), and the
# sub-step count (n = ceil(dt_couple / dt_stable), dt_stable = cfl sqrt(m_red / kn)).
# The errors are first order in the sub-step: D2's 1 % needs cfl <= 0.02; the
# work-precision sweep (scripts/work_precision.sh, docs/results/wp_README.md) runs 256
# such pairs at cfl 0.005-0.5 and compares e and t_c with the exact values.
run:
  name: "D2 two-disc collision, hooke"
  duration: 10 min
  coupling_interval: 1 min

grid: {nx: 2, ny: 2, dx: 10 km, dy: 10 km}

packing:
  kind: file
  file: elements/two_discs.txt

thermo: {model: none}

contact:
  model: hooke
  hooke:
    kn: 1e8 N/m
    damping_ratio: 0.3
    mu: 0.3

dynamics:
  coriolis: none
  ocean_drag: false
  cfl: 0.1

io:
  output_dir: output/two_discs
  history: {interval: 1 min}
  elements: {enabled: true, interval: 1 min}
