# The coupling API (coupler/): the BMI contract, the C interface, the Fortran module, the
# examples run against a slab ocean and compared bit for bit with a direct Model run, and G2.
set(COUPLER_SCENE "${PROJECT_SOURCE_DIR}/coupler/examples/slab_scene.yaml")

add_floes_test(coupler_bmi SOURCES test_bmi.cpp DEPS floes_coupler LABELS regression TIMEOUT 120)
add_floes_test(coupler_c_api SOURCES test_c_api.cpp DEPS floes_c LABELS regression TIMEOUT 120)

# G2: heat and fresh water given to the slab ocean through the API balance the ice budget
# to 1e-12 every step, with and without lateral melt.
add_floes_test(coupler_g2 SOURCES test_g2_budget.cpp DEPS floes_coupler LABELS regression TIMEOUT 120)
target_include_directories(coupler_g2 PRIVATE "${PROJECT_SOURCE_DIR}/coupler/examples")

# The examples' scene through the Model directly (`floes run` semantics), same slab ocean.
add_executable(floes_coupler_reference reference_model_run.cpp)
target_link_libraries(floes_coupler_reference PRIVATE floes_driver floes_model floes_options)
target_include_directories(floes_coupler_reference PRIVATE "${PROJECT_SOURCE_DIR}/coupler/examples")
target_compile_options(floes_coupler_reference PRIVATE -ffp-contract=off)

add_floes_script_test(coupler_reference_model
  COMMAND $<TARGET_FILE:floes_coupler_reference> "${COUPLER_SCENE}" result_model.txt
  LABELS regression TIMEOUT 120)
add_floes_script_test(coupler_example_cxx
  COMMAND $<TARGET_FILE:floes_couple_cxx> "${COUPLER_SCENE}" result_cxx.txt
  LABELS regression TIMEOUT 120)
set_tests_properties(coupler_reference_model PROPERTIES FIXTURES_SETUP coupler_model)
set_tests_properties(coupler_example_cxx PROPERTIES FIXTURES_SETUP coupler_cxx)
# Bit-for-bit: every exported value and the slab ocean state after the run.
add_floes_script_test(coupler_cxx_equals_model
  COMMAND ${CMAKE_COMMAND} -E compare_files result_cxx.txt result_model.txt
  LABELS regression TIMEOUT 60)
set_tests_properties(coupler_cxx_equals_model PROPERTIES FIXTURES_REQUIRED "coupler_cxx;coupler_model")

if(FLOES_HAVE_FORTRAN)
  enable_language(Fortran)
  add_floes_script_test(coupler_example_f90
    COMMAND $<TARGET_FILE:floes_couple_f90> "${COUPLER_SCENE}" result_f90.txt
    LABELS regression TIMEOUT 120)
  set_tests_properties(coupler_example_f90 PROPERTIES FIXTURES_SETUP coupler_f90)
  add_floes_script_test(coupler_f90_equals_model
    COMMAND ${CMAKE_COMMAND} -E compare_files result_f90.txt result_model.txt
    LABELS regression TIMEOUT 60)
  set_tests_properties(coupler_f90_equals_model PROPERTIES FIXTURES_REQUIRED "coupler_f90;coupler_model")

  # floes_mod from gfortran: names, units, grid, 1-based indices, error codes and messages.
  add_executable(test_floes_mod test_floes_mod.f90)
  target_link_libraries(test_floes_mod PRIVATE floes_fortran)
  set_target_properties(test_floes_mod PROPERTIES LINKER_LANGUAGE CXX)
  add_floes_script_test(coupler_fortran_module
    COMMAND $<TARGET_FILE:test_floes_mod> "${COUPLER_SCENE}"
    LABELS regression TIMEOUT 120)
endif()

# floes.h from a C compiler (C99, pedantic): a C host's coupling step and error messages.
add_executable(test_c_header test_c_header.c)
target_link_libraries(test_c_header PRIVATE floes_c)
set_target_properties(test_c_header PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                               LINKER_LANGUAGE CXX)
target_compile_options(test_c_header PRIVATE $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -pedantic -Werror>)
add_floes_script_test(coupler_c_header
  COMMAND $<TARGET_FILE:test_c_header> "${COUPLER_SCENE}"
  LABELS regression TIMEOUT 60)
