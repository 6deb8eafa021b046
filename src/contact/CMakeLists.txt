floes_add_module(contact
  SOURCES
    force_split.cpp
    hooke.cpp
    walls.cpp
  DEPS floes_neighbors floes_elements floes_core)
# The pair passes are vectorised only when sqrt needs no errno branch and selects between
# floating-point values may be evaluated speculatively; floes reads neither errno nor FP traps.
target_compile_options(floes_contact PRIVATE -fno-math-errno -fno-trapping-math)
