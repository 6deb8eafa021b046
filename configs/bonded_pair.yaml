# D4-like bonded pair in tension (VERIFICATION.md D4, PHYSICS §4), `hopkins` contact.
#
# Two touching discs (r = 500 m, 1 m ice, m = 7.2e8 kg) joined by one bond (created by
# gap, width L = 2 min(r_i, r_j) = 1000 m, rest length l0 = 1000 m); the left disc is
# fixed, the right one starts moving away at 1 m/s. With the direct calibration the bond
# tractions are linear in the stretch s: sigma_n = k_n s, k_n = E h_b / l0 = 1e6 N m-2, a
# force F = k_n L s = 1e9 N/m x s, so the right disc oscillates at omega = sqrt(k_n L / m)
# = 1.18 rad/s with amplitude v0 / omega = 0.85 m — beyond the tensile failure stretch
# s_f = sigma_t0 h_b / k_n = 0.5 m (sigma_t0 = 5e5 Pa). The bond fails in tension at
# t_f = asin(s_f omega / v0) / omega = 0.53 s and the disc leaves at
# sqrt(v0^2 - (omega s_f)^2) = 0.808 m/s (measured through Model::advance at this cfl:
# 0.8155 m/s, 0.9 % above; the D4 assertions are in tests/physics/bonded).
# What to look at: the right disc's speed after the break (element snapshots) and the
# bond count dropping from 1 to 0. No drag, no Coriolis, no wind, no thermodynamics, no
# bond damping.
run:
  name: "D4 bonded pair: tension to failure"
  duration: 1 min
  coupling_interval: 10 s

grid: {nx: 8, ny: 4, dx: 1 km, dy: 1 km}

packing:
  kind: file
  file: elements/bonded_pair.txt

thermo: {model: none}

contact:
  model: hopkins
  hopkins:
    initial_bonds: gap
    bond_gap: 0.01
    calibration: direct
    E: 1e9 Pa
    nu: 0.3
    sigma_t0: 5e5 Pa
    sigma_c0: 2.5e6 Pa
    zeta_b: 0
    zeta_c: 0.2
    failure: true

dynamics:
  coriolis: none
  ocean_drag: false
  cfl: 0.05

io:
  output_dir: output/bonded_pair
  history: {interval: 10 s}
  elements: {enabled: true, interval: 10 s}
