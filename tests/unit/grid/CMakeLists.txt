add_floes_test(test_grid SOURCES test_grid.cpp DEPS floes_grid LABELS unit TIMEOUT 60)
