# floes default scene — what `floes run` runs with no config file.
#
# An idealised basin about 1000 km across, with a coastline and an island, filled with 1.5 m
# ice in 7.5 km elements bonded into one sheet (Hopkins bonds on the shared edges of the
# initial power diagram). A cyclone (the Mehlmann et al. 2021 box-test wind shape, peak
# ~22 m/s at 100 km from its centre) crosses the basin diagonally over a clockwise gyre
# current. Coast elements line the land; the sheet cracks along lines (leads and ridges, the
# linear kinematic features of siconc), ridges against the coast and opens behind the storm. The atmosphere is the Semtner/Fletcher early-March climatology over a
# slab mixed layer at the freezing point: the ice grows, and open water freezes into
# frazil that becomes new elements. Three days, hourly coupling, 6-hourly mean history.
# The bonds are weak (sigma_t0 = 20 kPa) and the modulus low (E = 0.1 GPa) so that the
# storm cracks the sheet and the scene runs in well under two minutes on two cores.
run:
  name: "default: basin with an island under a moving cyclone"
  start: 2000-03-01
  calendar: noleap
  duration: 3 day
  coupling_interval: 1 hour


grid:                      # 50 x 50 cells of 20 km; plane projection labelled at 75 N
  nx: 50
  ny: 50
  dx: 20 km
  dy: 20 km
  projection: plane
  reference_latitude: 75
  pole_x: 500 km
  pole_y: 500 km
  land: basin_island
  basin:
    radius: 470 km
    island_radius: 70 km
    island_x: 140 km        # offset from the basin centre
    island_y: 60 km

packing:
  kind: hexagonal
  radius: 7.5 km

ice:
  thickness: 1.5 m
  snow_depth: 0.1 m

coast:
  layers: 1

forcing:
  wind:
    kind: cyclone
    center: [250 km, 250 km]
    center_velocity: [51.2 km/day, 51.2 km/day]
    speed_scale: 60 m/s
    s0: 1e-5
    decay_radius: 100 km
    convergence_angle: 72
  ocean:
    kind: gyre
    gyre_speed: 0.05 m/s

thermo:
  model: zero_layer
  atmosphere: semtner_fletcher
  ocean: slab
  ocean_temperature: 271.314 K   # the freezing point of 34 psu water
  slab_ocean:
    mixed_layer_depth: 20 m
  h_min_new: 0.3 m              # new elements from frazil: 0.3 m thick, 7.5 km radius
  new_element_radius: 7.5 km

dynamics:
  coriolis: grid_latitude
  cfl: 0.15

io:
  output_dir: output/default
  history:
    interval: 6 hour

contact:
  model: hopkins
  hopkins:
    E: 1e8 Pa
    sigma_t0: 2e4 Pa
    sigma_c0: 1e5 Pa
    mu: 0.5

restart:
  at_end: false            # a demo: no restart file
