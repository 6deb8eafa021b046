# R1 (VERIFICATION.md): exact restart. A 10-day run and a 5-day run + restart + 5 days give
# bit-for-bit identical restart files and history records, for a scene with thermodynamics,
# a slab ocean, element creation and removal and hooke contacts, also when the restart falls
# between output times; restarts from an incompatible configuration or version fail clearly.
add_floes_test(restart_r1 SOURCES test_restart.cpp DEPS floes_driver floes_io floes_model
  LABELS regression TIMEOUT 120)
