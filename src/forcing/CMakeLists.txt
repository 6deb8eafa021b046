floes_add_module(forcing
  SOURCES external_forces.cpp ocean_kick.cpp velocity_fields.cpp
  DEPS floes_core)
# The half-kick solvers: no FMA contraction (the same bits at every instruction-set level and on
# every CPU), sqrt and selects vectorised without the errno branch (floes reads neither errno nor
# FP traps).
set_source_files_properties(ocean_kick.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
