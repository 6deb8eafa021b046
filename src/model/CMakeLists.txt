# Explicit velocity-Verlet pieces (kick, drift, kick-drift; the Model's fused kick-kick-drift).
floes_add_module(integrator
  SOURCES integrator.cpp
  DEPS floes_forcing floes_elements floes_core)
# No FMA contraction (as in forcing/ocean_kick.cpp): with FLOES_NATIVE too, drift_range then
# gives the same bits called alone and inlined into kick_kick_drift.
set_source_files_properties(integrator.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# The Model: owns state and components, advances one coupling step (ARCHITECTURE).
floes_add_module(model
  SOURCES model.cpp scene_setup.cpp coupling_fields.cpp thermo_stage.cpp model_state.cpp
  DEPS floes_thermo floes_integrator floes_bonds floes_contact floes_neighbors floes_parallel floes_forcing floes_remap floes_grid floes_elements floes_core)
