# Strain-rate invariants and deformation statistics (src/io/deformation.hpp; D10) on analytic
# velocity fields: exact to round-off.
add_floes_test(test_deformation SOURCES test_deformation.cpp DEPS floes_io LABELS unit TIMEOUT 60)
