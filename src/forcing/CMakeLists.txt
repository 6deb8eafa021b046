floes_add_module(forcing
  SOURCES external_forces.cpp velocity_fields.cpp
  DEPS floes_core)
