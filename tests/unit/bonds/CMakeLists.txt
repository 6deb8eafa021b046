add_floes_test(test_bond_table SOURCES test_bond_table.cpp DEPS floes_bonds LABELS unit)
add_floes_test(test_hopkins_config SOURCES test_hopkins_config.cpp DEPS floes_bonds LABELS unit)
add_floes_test(test_sincos_block SOURCES test_sincos_block.cpp DEPS floes_bonds LABELS unit)
add_floes_test(test_bond_pass SOURCES test_bond_pass.cpp DEPS floes_bonds LABELS unit)
# the same bits at every instruction-set level (baseline, AVX2, AVX-512) on a cracking plate
add_floes_test(test_bond_repro SOURCES test_bond_repro.cpp DEPS floes_bonds LABELS unit)
# a window's two-pass forces (owned pass before the halo, ghost pass after) give the serial bits
add_floes_test(test_hopkins_window SOURCES test_hopkins_window.cpp DEPS floes_bonds floes_neighbors LABELS unit)
# the calibration tool runs on a hexagonal lattice, and refuses an unrepresentable nu
add_floes_script_test(floes_calibrate_hexagonal COMMAND $<TARGET_FILE:floes_calibrate> --E 1e9 --nu 0.3 --n 8 LABELS unit TIMEOUT 60)
add_floes_script_test(floes_calibrate_rejects_nu COMMAND $<TARGET_FILE:floes_calibrate> --nu 0.4 LABELS unit TIMEOUT 60)
set_tests_properties(floes_calibrate_rejects_nu PROPERTIES WILL_FAIL TRUE)
