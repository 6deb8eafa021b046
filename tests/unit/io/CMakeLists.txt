add_floes_test(test_history SOURCES test_history.cpp DEPS floes_io LABELS unit TIMEOUT 60)

# A sample history written through grid -> remap -> SIMIP fields -> HistoryWriter, then read
# by scripts/check_output.py (xarray), ncdump -h and cdo sinfo.
add_executable(write_sample_history write_sample_history.cpp)
target_link_libraries(write_sample_history PRIVATE floes_io floes_remap)
add_floes_script_test(test_output_files
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_output_checks.sh $<TARGET_FILE:write_sample_history>
          ${PROJECT_SOURCE_DIR}
  LABELS unit TIMEOUT 120)
set_tests_properties(test_output_files PROPERTIES SKIP_RETURN_CODE 77)
