# Default basin under the synthetic normal year of forcing/make_normal_year.py: a data
# atmosphere (6-hourly, lat/lon grid, regridded) and a data ocean (monthly, on the grid)
# repeated every year. Generate the forcing first:
#   /usr/bin/python3 forcing/make_normal_year.py --out forcing/data
# then: floes run forcing/normal_year.yaml   (docs/user-guide-forcing.md)
run:
  name: "default basin under a synthetic normal year"
  start: 2000-03-01
  calendar: noleap
  duration: 10 day
  coupling_interval: 1 hour
  output_dir: output/normal_year

grid:                      # as configs/default.yaml: 50 x 50 cells of 20 km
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
    island_x: 140 km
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
  source: coupled          # winds, currents and the sea-surface slope from the import fields
  files:
    atmosphere:
      file: data/normal_year_atmosphere.nc   # relative to this file
      cyclic: true
    ocean:
      file: data/normal_year_ocean.nc
      cyclic: true

dynamics:
  coriolis: grid_latitude
  cfl: 0.15

contact:
  model: hooke
  hooke:
    kn: 1e8 N/m
    damping_ratio: 0.5
    mu: 0.5
