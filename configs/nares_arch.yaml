# D11 ice arch in a channel (VERIFICATION.md D11; Nares Strait-like), `hopkins` contact.
#
# A 240 km x 120 km basin closed by walls; a barrier of fixed discs across it at x = 160 km
# leaves a 40 km neck (y = 40-80 km). Upstream (x < 150 km) 1 m ice in bonded discs of 2 km
# radius (hexagonal lattice, bonds between touching discs); downstream open water. A steady
# 10 m/s wind along the channel (+x) pushes the ice into the neck, with ocean drag, no
# Coriolis, no thermodynamics; 2 days. The element file comes from
# scripts/wp_nares_arch_elements.py (--radius for other element sizes).
# What shows: with the default cohesion (sigma_t0 = 5e5 Pa, i.e. 5e5 N/m for 1 m ice) the
# wind stress integrated over the 150 km fetch (~2e4 N/m, ~7e4 N/m concentrated on the neck)
# is held by an arch spanning the neck and the ice stops; lower contact.hopkins.sigma_t0
# (and sigma_c0) by 10-100x to see the arch fail and the ice stream through the neck.
# Measured through Model::advance: default strengths, no element past the barrier after 2
# days and the pack at rest (max speed 2e-4 m/s, 0.4 % of the area ridged at the neck);
# sigma_t0 = 5e3 Pa, sigma_c0 = 2.5e4 Pa: 38 elements through the neck by 45 h and the
# stream still moving at 0.24 m/s.
# What to look at: siconc and sispeed downstream of the barrier (history), bond breaks.
# Stiffness: E = 1e8 Pa (softer than sea ice, to keep the sub-step ~1 s; the elastic
# strains here are ~1e-4 either way).
run:
  name: "D11 ice arch in a channel with a 40 km neck"
  duration: 2 day
  coupling_interval: 1 hour

grid: {nx: 48, ny: 24, dx: 5 km, dy: 5 km}

packing:
  kind: file
  file: elements/nares_arch_r2km.txt

walls:
  left: {enabled: true}
  right: {enabled: true}
  bottom: {enabled: true}
  top: {enabled: true}
  kn: 1e8 N/m
  damping_ratio: 0.5
  mu: 0.3

thermo: {model: none}

forcing:
  wind: {kind: uniform, u: 10 m/s, v: 0 m/s}

contact:
  model: hopkins
  hopkins:
    initial_bonds: gap
    bond_gap: 0.01
    E: 1e8 Pa
    nu: 0.3
    sigma_t0: 5e5 Pa
    sigma_c0: 2.5e6 Pa
    friction_angle: 30
    mu: 0.5
    ridging: true

dynamics:
  coriolis: none
  tilt: none
  cfl: 0.15

io:
  output_dir: output/nares_arch
  history: {interval: 6 hour}
