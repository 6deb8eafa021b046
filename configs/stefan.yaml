# T1-like Stefan growth at scene level: one column of 0.2 m bare ice under a cold, dark,
# calm atmosphere over water at the freezing point, no snow, no ocean heat flux; 100 days.
#
# What it shows: congelation growth h(t) under conduction through the ice. The exact
# Stefan law h^2 = h0^2 + 2 k_i dT t / (rho_i L_f) holds for a FIXED surface temperature;
# here the surface temperature comes from the surface energy balance (the model has no key
# to prescribe it), so the scene grows slightly slower than Stefan with dT = T_f - T_air.
# The exact T1 check (within 0.1 % after 100 days) and its work-precision sweep over the
# thermodynamic step run the zero-layer column kernel with a prescribed surface
# temperature: tests/physics/thermo/test_stefan.cpp, tests/bench/work_precision/wp_stefan.cpp.
# What to look at: sithick (history) growing from 0.2 m to about 1.3 m; the growth term
# sidmassgrowthbot; the mass budget closing each step.
run:
  name: "T1 Stefan-like growth of one column"
  duration: 100 day
  coupling_interval: 1 hour

grid: {nx: 1, ny: 1, dx: 20 km, dy: 20 km}

packing:
  kind: file
  file: elements/one_column.txt

dynamics: {enabled: false}
contact: {model: none}

thermo:
  model: zero_layer
  atmosphere: constant
  atm: {sw_down: 0, lw_down: 215 W/m2, t_air: 251.15 K, q_air: 0, snowfall: 0}
  ocean: fixed
  ocean_temperature: 271.35 K
  ocean_heat_flux_mode: prescribed
  ocean_heat_flux: 0
  lateral_melt: false

io:
  output_dir: output/stefan
  history: {interval: 1 day}
