add_floes_test(test_neighbors SOURCES test_neighbors.cpp
  DEPS floes_neighbors floes_elements floes_core LABELS unit TIMEOUT 120)
