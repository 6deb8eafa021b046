add_floes_test(test_config SOURCES test_config.cpp DEPS floes_core LABELS unit)
add_floes_test(test_calendar SOURCES test_calendar.cpp DEPS floes_core LABELS unit)
add_floes_test(test_aligned_vector SOURCES test_aligned_vector.cpp DEPS floes_core LABELS unit)
