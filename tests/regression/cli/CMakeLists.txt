# Command-line behaviour: bad input gives one clear error and a non-zero exit (R4), the
# embedded default scene validates, describe lists every key.
add_floes_script_test(cli_errors
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh" "$<TARGET_FILE:floes>" "${PROJECT_SOURCE_DIR}"
  LABELS regression TIMEOUT 120)
