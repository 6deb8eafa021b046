floes_add_module(grid
  SOURCES grid.cpp grid_file.cpp
  DEPS floes_core
  PUBLIC_LIBS netCDF::netcdf)
