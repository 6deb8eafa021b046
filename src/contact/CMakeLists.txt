floes_add_module(contact
  SOURCES
    hooke.cpp
  DEPS floes_neighbors floes_elements floes_core)
