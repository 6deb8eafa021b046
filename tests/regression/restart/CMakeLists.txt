# R1 (VERIFICATION.md): exact restart. A 10-day run and a 5-day run + restart + 5 days give
# bit-for-bit identical restart files and history records, for a scene with thermodynamics,
# a slab ocean, element creation and removal and hooke contacts, also when the restart falls
# between output times; restarts from an incompatible configuration or version fail clearly.
add_floes_test(restart_r1 SOURCES test_restart.cpp DEPS floes_driver floes_io floes_model
  LABELS regression TIMEOUT 300)

# The same through the command line: `floes run --restart FILE`, exit codes and messages.
add_floes_script_test(restart_cli
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_restart_cli.sh" "$<TARGET_FILE:floes>"
          "${CMAKE_CURRENT_SOURCE_DIR}/restart_scene.yaml"
  LABELS regression TIMEOUT 60)

# R1 for the lab-scene walls: configs/uniaxial_tension.yaml's glued pulling walls, 20 steps
# vs 10 + restart + 10, bit for bit (positions, reactions, glued sets).
add_floes_test(restart_walls SOURCES test_restart_walls.cpp DEPS floes_driver floes_io floes_model
  LABELS regression TIMEOUT 120)
