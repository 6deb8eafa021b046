floes_add_module(remap
  SOURCES remap.cpp coast_elements.cpp simip_fields.cpp
  DEPS floes_grid floes_elements floes_parallel floes_core
  PUBLIC_LIBS Eigen3::Eigen)
