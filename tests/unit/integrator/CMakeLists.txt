# The velocity-Verlet pieces the Model runs: the drift (its maximum speed, NaN kept) and the
# fused kick-kick-drift, bit for bit the separate passes.
add_floes_test(test_integrator SOURCES test_integrator.cpp
  DEPS floes_integrator floes_forcing floes_elements floes_core LABELS unit TIMEOUT 60)
