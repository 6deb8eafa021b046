floes_add_module(elements
  SOURCES element_store.cpp packing.cpp power_diagram.cpp element_file.cpp
  DEPS floes_core)
