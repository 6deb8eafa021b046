# P1 through `floes run`: the LAMMPS peer's packing as floes elements (scripts/p1_packing.py,
# configs/p1_packing.yaml) keeps LAMMPS's masses and disc inertias.
add_floes_script_test(p1_packing
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_p1_packing.sh" "$<TARGET_FILE:floes>" "${PROJECT_SOURCE_DIR}"
  LABELS regression TIMEOUT 60)
