# Forcing from files: the netCDF reader (io/forcing_reader) and the driver's data models.
add_floes_test(test_forcing_reader SOURCES test_forcing_reader.cpp DEPS floes_io LABELS unit TIMEOUT 60)
