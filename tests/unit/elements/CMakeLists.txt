add_floes_test(test_power_diagram SOURCES test_power_diagram.cpp DEPS floes_elements LABELS unit
               TIMEOUT 120)
add_floes_test(test_packing SOURCES test_packing.cpp DEPS floes_elements LABELS unit TIMEOUT 120)
add_floes_test(test_element_file SOURCES test_element_file.cpp DEPS floes_elements LABELS unit)
add_floes_test(test_element_store SOURCES test_element_store.cpp DEPS floes_elements LABELS unit)
