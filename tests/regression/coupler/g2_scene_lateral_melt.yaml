# G2 (VERIFICATION.md): the coupling example scene (coupler/examples/slab_scene.yaml) with
# column thermodynamics and lateral melt (the full G2 case), run through the
# coupling API against a slab ocean. Every kilogram of water the ice gives the ocean
# (Si_ifrac * Fioi_meltw * cell area * dt) must match the ice budget's melt minus growth.
run:
  name: "G2 with lateral melt: slab ocean through the coupling API"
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

thermo:
  model: zero_layer
  lateral_melt: true
