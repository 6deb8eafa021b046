# Strain-rate invariants and deformation statistics (src/io/deformation.hpp; D10) on analytic
# velocity fields: exact to round-off.
add_floes_test(test_deformation SOURCES test_deformation.cpp DEPS floes_io LABELS unit TIMEOUT 60)
# The same definitions in scripts/deformation_stats.py (history files): analytic fields, the
# statistics and the `history` command on a small netCDF file (skipped without netCDF4).
add_floes_script_test(test_deformation_stats
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_deformation_stats.py"
          "${PROJECT_SOURCE_DIR}"
  LABELS unit TIMEOUT 60)
set_tests_properties(test_deformation_stats PROPERTIES SKIP_RETURN_CODE 77)
