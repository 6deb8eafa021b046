floes_add_module(io
  SOURCES history_writer.cpp forcing_reader.cpp restart.cpp deformation.cpp
  DEPS floes_grid floes_elements floes_core
  PUBLIC_LIBS netCDF::netcdf Eigen3::Eigen)
