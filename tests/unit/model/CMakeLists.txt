add_floes_test(test_model SOURCES test_model.cpp DEPS floes_model LABELS unit)
