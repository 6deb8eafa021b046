add_floes_test(test_free_drift SOURCES test_free_drift.cpp DEPS floes_forcing LABELS physics)
