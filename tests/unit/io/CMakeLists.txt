add_floes_test(test_history SOURCES test_history.cpp DEPS floes_io LABELS unit TIMEOUT 60)
