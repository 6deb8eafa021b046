add_floes_test(test_thermo_column SOURCES test_column.cpp DEPS floes_thermo LABELS unit TIMEOUT 60)
add_floes_test(test_thermo_surface_sweep SOURCES test_surface_sweep.cpp DEPS floes_thermo
  LABELS unit TIMEOUT 60)
add_floes_test(test_thermo_slot SOURCES test_slot.cpp DEPS floes_thermo LABELS unit TIMEOUT 60)
add_floes_test(test_thermo_open_water SOURCES test_open_water.cpp DEPS floes_thermo
  LABELS unit TIMEOUT 60)
