add_floes_test(test_remap SOURCES test_remap.cpp DEPS floes_remap LABELS unit TIMEOUT 120)
