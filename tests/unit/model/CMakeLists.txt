add_floes_test(test_model SOURCES test_model.cpp DEPS floes_model LABELS unit)
add_floes_test(test_balance_verdict SOURCES test_balance_verdict.cpp DEPS floes_model LABELS unit)
