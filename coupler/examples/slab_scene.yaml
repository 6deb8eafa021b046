# A small scene for the coupling examples (coupler/examples, docs/user-guide-coupling.md):
# a 160 km x 80 km channel with land along both sides, half filled with 1 m ice in 4 km
# elements. The host — a slab mixed-layer ocean with data winds, written once in C++ and
# once in Fortran — sets the forcing through the coupling API each hour and takes the
# ice-ocean fluxes back. One day, hourly coupling.
run:
  name: "coupling example: channel over a slab ocean"
  start: 2000-03-01
  calendar: noleap
  duration: 1 day
  coupling_interval: 1 hour

grid:                     # 16 x 8 cells of 10 km; land outside the 60 km wide channel
  nx: 16
  ny: 8
  dx: 10 km
  dy: 10 km
  projection: plane
  reference_latitude: 75
  land: channel
  channel:
    width: 60 km

packing:                  # ice in the western half of the channel; open water to the east
  kind: hexagonal
  radius: 4 km
  box: [0 km, 90 km, 0 km, 80 km]

ice:
  thickness: 1 m
  snow_depth: 0.1 m

coast:
  layers: 1

forcing:
  source: coupled         # winds and currents come from the host through the API

dynamics:
  coriolis: grid_latitude

contact:
  model: hooke
  hooke:
    kn: 1e7 N/m
    damping_ratio: 0.5
