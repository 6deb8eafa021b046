# arctic_basin: an idealised Arctic Ocean for multi-year climate runs (issue 8, P3, R3).
#
# Geometry (grid.land: basin_strait, src/grid/grid.hpp): a circular basin 3000 km across
# (radius 1500 km) with land around it, three islands (radii 150, 120 and 100 km: a
# Franz-Josef-, a Severnaya-Zemlya- and a Banks-Island-like obstacle), and a 150 km wide,
# 200 km long strait on the +x side (a Fram-Strait analogue) that leads to a closed marginal
# sea of radius 300 km (a Greenland-Sea analogue) where exported ice piles up and melts in
# summer. 50 km grid cells (the coupling grid: about one element per cell), plane
# projection labelled at 80 N about the basin centre. Coast elements (fixed, radius 12.5 km,
# two layers) line the land. Coast note: ridging shrinks an element's footprint radius, and
# a disc smaller than 0.41 of the coast radius passes the holes of the coast's square
# lattice: one layer of 50 km coast elements let 50 km elements through within two months,
# two layers of 25 km ones let a 12.5 km element shrunk to 9 km through within four days
# (the remap then stops the run, naming the element); hence coast elements of half the
# element radius in two layers.
#
# Ice: 2 m ice with 0.2 m snow on 1 January in elements of 25 km radius (packing.radius, the
# convention of every scene here: 50 km across) on a hexagonal lattice, bonded into one sheet
# by Hopkins bonds on the shared edges of the initial power diagram; bonds break in tension,
# compression and shear, unbonded contacts ridge (plastic overlap turned into thickness).
#
# Forcing (synthetic normal year, repeated every year):
#  - thermodynamic fluxes: the Semtner (1976) / Fletcher monthly climatology of
#    VERIFICATION.md (SW, LW, sensible, latent) with 0.4 m/yr of snow on the Maykut &
#    Untersteiner schedule; no data files;
#  - wind (forcing.wind.kind: arctic, src/forcing/velocity_fields.hpp): an anticyclonic
#    Beaufort High (peak 6 m/s at 600 km, +-50 % over the year, strongest mid-January)
#    centred 500 km from the basin centre on the side away from the strait, a uniform
#    3 m/s (+-30 %) transpolar-drift wind toward the strait, and a cyclone born every 5 days
#    on the basin rim crossing a chord of the basin at 600 km/day (the Mehlmann et al. 2021
#    cyclone shape, peak ~17 m/s at 300 km, +-40 % over the year, growing and decaying over
#    its crossing; the tracks advance by the golden angle so they sample the whole basin);
#  - ocean: a clockwise gyre current of 2 cm/s (the box-test shape about the grid centre),
#    geostrophic tilt;
#  - the slab ocean (thermo.ocean: slab, 30 m mixed layer, 2 W m-2 from below): open water
#    warms in summer (lateral melt) and freezes in autumn into frazil that becomes new
#    elements or, in a cell that holds ice, consolidates onto that ice (below).
#
# Perennial ice (docs/results/arctic_seasons.md): with the slab ocean alone the first summer
# melted 84 % of the ice volume (150 km elements), and at 50 km elements the leads stayed
# open all winter (12-13 % open water) and took in the spring sun (September kept 42 % of
# the March volume). Three choices of the slab
# ocean, each a correction of a discretisation artefact (September then keeps 55 % of the
# March volume, 2.4-2.5 m mean thickness in March, at 50 km elements):
#  - thermo.frazil_collection_thickness: 0.5 m. Frazil in a lead is herded against the floes
#    and the lead freezes over at the lead-closing thickness h0 = 0.5 m (Hibler 1979): the
#    cell's frazil joins the elements in it (volume, and area volume / h0 up to the cell's
#    open water). Without it a lead waited for one new element's worth of frazil (1 m over
#    an 18 km disc: ~100 winter days) and stayed open water all winter into the summer.
#  - thermo.slab_ocean.spill_capped_ice: true. Discs carry their ice area 1.10 times denser
#    than their hexagonal share; on cells of the element size the remapped ice area
#    alternates above and below the cell area, and the cap at concentration 1 showed open
#    water of 3-5 % of the basin in a closed pack, absorbing the summer sun. The excess now
#    covers the neighbours' open water.
#  - thermo.slab_ocean.limit_ocean_heat_flux: true. The bulk ocean-to-ice flux
#    rho_w c_w c_h u* (T_w - T_f) takes at most the mixed layer's heat above freezing per
#    3-hour step (CICE frzmlt_bottom_lateral); under a storm's u* it took more, supercooling
#    the layer into frazil while the floes melted from below.
#
# Why these numbers (the stable sub-step): the Model's sub-step is
# cfl sqrt(m_min / (2 k_max)) with m_min the lightest mobile element (rho h pi r^2) and
# k_max >= E h_max the stiffest contact, so dt ~ cfl r_min sqrt(rho / E) sqrt(h_min / h_max):
# set by the smallest and thinnest element anywhere against the thickest. New elements from
# frazil must fit inside one grid cell (src/model/thermo_stage.cpp places them on a 4 x 4
# lattice of the cell: radius <= 0.375 of the cell), so on 50 km cells they get 18 km
# (thermo.new_element_radius) and 1 m (thermo.h_min_new): m_new / m_0 = 0.26 of the initial
# elements' mass, a sub-step ~0.5 of the initial one once they appear (0.5 m would make it
# ~0.36; on a 25 km grid the 9 km elements would make it ~0.25). The fixed coast elements
# do not limit it (a pair with a fixed element has the mobile element's mass). Melting ice
# thins toward zero while ridged ice thickens: with the default mass floor
# (ice.h_min_mass = 0.05 m) the sub-step of a 100 km-element run fell from 54 s in January
# to 6.7 s in September; the floor is 0.25 m here (thin ice then drifts as if 0.25 m
# thick: its inertia is overestimated, its wind and drag forces are not). The modulus is E = 0.1 GPa (the default scene's: the low effective modulus
# of DEM sea-ice models; stiffer sheets only shorten the sub-step, the drift and
# deformation of a 25 km-element pack are set by the strengths). Bonds: sigma_t0 = 20 kPa,
# sigma_c0 = 100 kPa (weak enough that the storms crack the sheet into leads).
#
# Run length: run.duration (10 years here, the R3 stress run; the SYPD bench and the CTest
# shorten it with --set run.duration=...). Coupling every 3 hours; daily history means.
#
#   floes run configs/arctic_basin.yaml
#   floes run configs/arctic_basin.yaml --set run.duration='30 day' --out out/ab
#
# What to look at: siconc and sithick (leads and ridges along the cyclone tracks, the
# thickness build-up against the coast downstream of the drift, ice export through the
# strait), the seasonal cycle of the ice volume, and the closed mass budget each step.
run:
  name: "arctic_basin: idealised Arctic Ocean, normal-year forcing"
  start: 2000-01-01
  calendar: noleap
  duration: 3650 day
  coupling_interval: 3 hour

grid:
  nx: 80                    # 4000 km x 3200 km of 50 km cells
  ny: 64
  dx: 50 km
  dy: 50 km
  projection: plane
  reference_latitude: 80
  pole_x: 1625 km           # the basin centre
  pole_y: 1600 km
  land: basin_strait
  basin:
    radius: 1500 km
    center_x: -375 km       # offset from the grid centre (2000 km, 1600 km)
    center_y: 0 km
    islands: [900 km, 800 km, 150 km,  -600 km, -900 km, 120 km,  -900 km, 700 km, 100 km]
    strait_angle: 0
    strait_width: 150 km
    strait_length: 200 km
    sea_radius: 300 km

packing:
  kind: hexagonal
  radius: 25 km

ice:
  thickness: 2.0 m
  snow_depth: 0.2 m
  h_min_mass: 0.25 m        # mass floor of thin (melting) ice: see "the stable sub-step"

coast:
  layers: 2
  radius: 12.5 km           # half the element radius: see the coast note above

forcing:
  wind:
    kind: arctic
    speed_scale: 15 m/s     # cyclone W: peak W s0 r0 / e = 16.6 m/s
    s0: 1e-5
    decay_radius: 300 km
    convergence_angle: 72
    arctic:
      high_center: [1125 km, 2100 km]
      high_speed: 6 m/s
      high_radius: 600 km
      high_seasonal: 0.5
      drift_speed: 3 m/s
      drift_angle: 0
      drift_seasonal: 0.3
      basin_center: [1625 km, 1600 km]
      basin_radius: 1500 km
      cyclone_interval: 5 day
      cyclone_speed: 600 km/day
      cyclone_first_angle: 200
      cyclone_seasonal: 0.4
      winter_peak_day: 15
  ocean:
    kind: gyre
    gyre_speed: 0.02 m/s

thermo:
  model: zero_layer
  atmosphere: semtner_fletcher
  semtner: {snow_per_year: 0.40 m, schedule: maykut_untersteiner}
  ocean: slab
  ocean_temperature: 271.314 K    # the freezing point of 34 psu water
  slab_ocean:
    mixed_layer_depth: 30 m
    deep_heat_flux: 2 W/m2
    spill_capped_ice: true        # see "Perennial ice" above
    limit_ocean_heat_flux: true
  lateral_melt: true
  h_min_new: 1.0 m
  new_element_radius: 18 km
  frazil_collection_thickness: 0.5 m   # h0, Hibler (1979)

dynamics:
  coriolis: grid_latitude
  cfl: 0.15

contact:
  model: hopkins
  hopkins:
    E: 1e8 Pa
    sigma_t0: 2e4 Pa
    sigma_c0: 1e5 Pa
    mu: 0.5

io:
  output_dir: output/arctic_basin
  history:
    interval: 1 day
    split: year

restart:
  at_end: true
  interval: 365 day
