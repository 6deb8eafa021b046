add_floes_test(test_config SOURCES test_config.cpp DEPS floes_core LABELS unit)
