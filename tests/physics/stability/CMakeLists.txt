# R3 stability stress (VERIFICATION.md) through the Model API, and validation of every
# scene in configs/.
add_floes_test(test_stability SOURCES test_stability.cpp DEPS floes_driver floes_model
  LABELS physics TIMEOUT 120)
target_compile_definitions(test_stability PRIVATE FLOES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every configs/*.yaml passes `floes validate`.
add_floes_script_test(configs_validate
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/validate_configs.sh" "$<TARGET_FILE:floes>"
          "${PROJECT_SOURCE_DIR}/configs"
  LABELS regression TIMEOUT 120)
