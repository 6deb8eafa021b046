floes_add_module(elements
  SOURCES element_store.cpp
  DEPS floes_core)
