floes_add_module(neighbors
  SOURCES neighbor_list.cpp pair_history.cpp
  DEPS floes_elements floes_core)
