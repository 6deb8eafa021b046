# Forcing from files: the netCDF reader (io/forcing_reader) and the driver's data models.
add_floes_test(test_forcing_reader SOURCES test_forcing_reader.cpp DEPS floes_io LABELS unit TIMEOUT 60)
# The data models are compiled in directly (they also belong to floes_driver) so that this
# test needs only the model and io libraries.
add_floes_test(test_data_models
  SOURCES test_data_models.cpp ${PROJECT_SOURCE_DIR}/src/driver/data_models.cpp
  DEPS floes_model floes_io LABELS unit TIMEOUT 180)
target_compile_definitions(test_data_models PRIVATE FLOES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
