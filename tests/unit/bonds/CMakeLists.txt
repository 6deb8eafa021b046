add_floes_test(test_bond_table SOURCES test_bond_table.cpp DEPS floes_bonds LABELS unit)
add_floes_test(test_hopkins_config SOURCES test_hopkins_config.cpp DEPS floes_bonds LABELS unit)
