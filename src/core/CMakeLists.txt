floes_add_module(core
  SOURCES config.cpp units.cpp log.cpp calendar.cpp aligned_vector.cpp
  PUBLIC_LIBS yaml-cpp udunits2)
