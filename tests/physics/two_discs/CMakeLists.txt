add_floes_test(test_two_discs SOURCES test_two_discs.cpp
  DEPS floes_contact floes_neighbors floes_integrator floes_elements floes_core
  LABELS physics TIMEOUT 120)
