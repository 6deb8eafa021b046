add_floes_test(test_thermo_stefan SOURCES test_stefan.cpp DEPS floes_thermo LABELS physics
  TIMEOUT 60)
add_floes_test(test_thermo_seasonal_cycle SOURCES test_seasonal_cycle.cpp DEPS floes_thermo
  LABELS physics TIMEOUT 120)
add_floes_test(test_thermo_budget_scene SOURCES test_budget_scene.cpp DEPS floes_thermo
  LABELS physics TIMEOUT 60)
