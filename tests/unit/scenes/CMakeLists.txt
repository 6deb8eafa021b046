# Land masks of the idealised scenes (grid.land) and the arctic_basin wind field.
add_floes_test(test_land_masks SOURCES test_land_masks.cpp DEPS floes_driver floes_model LABELS unit TIMEOUT 60)
target_compile_definitions(test_land_masks PRIVATE FLOES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_floes_test(test_arctic_wind SOURCES test_arctic_wind.cpp DEPS floes_forcing floes_core
  LABELS unit TIMEOUT 60)
# The seasonal cycle of arctic_basin's thermodynamics at 100 km elements without dynamics
# (one year, ~5 s): budgets and the documented seasonal numbers.
add_floes_test(test_arctic_seasons SOURCES test_arctic_seasons.cpp DEPS floes_driver floes_model
  LABELS unit TIMEOUT 120)
target_compile_definitions(test_arctic_seasons PRIVATE FLOES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
