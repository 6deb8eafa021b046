# Explicit velocity-Verlet pieces (kick, drift, fused kick-drift).
floes_add_module(integrator
  SOURCES integrator.cpp
  DEPS floes_elements floes_core)
