# R2 (VERIFICATION.md): answers independent of the number of MPI ranks. Registered only when
# floes is built with MPI and mpiexec is found; ranks are oversubscribed (--oversubscribe),
# so 4 ranks run on a 2-core machine (correctness, not speed).
if(FLOES_WITH_MPI AND TARGET MPI::MPI_CXX AND MPIEXEC_EXECUTABLE)
  # Communicator, reproducible sums and blocks on 1, 3 and 4 ranks (each rank checks the
  # collective results against values it computes alone).
  add_executable(test_parallel_mpi test_parallel_mpi.cpp)
  target_link_libraries(test_parallel_mpi PRIVATE floes_parallel GTest::gtest)
  foreach(np 1 3 4)
    add_test(NAME parallel_mpi_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root -np ${np}
                     $<TARGET_FILE:test_parallel_mpi>)
    set_tests_properties(parallel_mpi_np${np} PROPERTIES LABELS "regression;mpi" TIMEOUT 60)
  endforeach()

  # Whole state (elements, pair histories, bonds, thermodynamics) after every coupling step
  # on 2 and 4 ranks against a serial Model in the same process.
  add_executable(test_state_mpi test_state_mpi.cpp)
  target_link_libraries(test_state_mpi PRIVATE floes_driver floes_model GTest::gtest)
  foreach(np 2 4)
    add_test(NAME state_mpi_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root -np ${np}
                     $<TARGET_FILE:test_state_mpi>)
    # (~20 s on 4 ranks on 2 idle cores; 136 s with two busy loops beside it: the timeout is
    # a guard against a hang, with room for a loaded machine)
    set_tests_properties(state_mpi_np${np} PROPERTIES LABELS "regression;mpi" TIMEOUT 300)
  endforeach()

  # (a) Bonded hopkins sheet with bonds breaking and ridging: the default scene with 20 km
  # elements for 2 hours, a small skin for many neighbor rebuilds (elements change rank).
  add_floes_script_test(mpi_r2_bonded
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_r2.sh" "$<TARGET_FILE:floes>"
            "${MPIEXEC_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/configs/default.yaml"
            80 0 0 100 "1 hour"
            --set "packing.radius=20 km" --set "run.duration=2 hour"
            --set "io.history.interval=1 hour" --set restart.at_end=true
            --set dynamics.skin_fraction=0.02
    LABELS regression mpi TIMEOUT 120)
  # (c) Lab scene with moving walls, two bonded plates ridging against each other, element
  # snapshots (floes_elements.nc) compared too; explicit kicks: no communication at all.
  add_floes_script_test(mpi_r2_walls
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_r2.sh" "$<TARGET_FILE:floes>"
            "${MPIEXEC_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/configs/ridging_plates.yaml"
            0 0 0 0 "1 min" --set "run.duration=2 min"
    LABELS regression mpi TIMEOUT 60)
  # (d) The shipped arctic_basin scene (slab ocean with frazil, geostrophic tilt, Coriolis
  # from the grid, bonds failing, ridging, coast elements) for 1 day: the climate scene,
  # with blocks that follow the measured balance.
  add_floes_script_test(mpi_r2_arctic
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_r2.sh" "$<TARGET_FILE:floes>"
            "${MPIEXEC_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/configs/arctic_basin.yaml"
            300 0 0 100 "12 hour"
            --set "run.start=2000-01-01" --set "run.duration=1 day"
            --set "io.history.interval=6 hour" --set restart.at_end=true
    LABELS regression mpi TIMEOUT 360)
  # The command line under mpirun: errors stop every rank (exit 2, one message), one summary.
  add_floes_script_test(mpi_cli
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_cli.sh" "$<TARGET_FILE:floes>"
            "${MPIEXEC_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/thermo_scene.yaml"
    LABELS regression mpi TIMEOUT 60)
  # (b) Thermodynamics with frazil creation and removal, slab ocean, hooke contacts.
  add_floes_script_test(mpi_r2_thermo
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_r2.sh" "$<TARGET_FILE:floes>"
            "${MPIEXEC_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/thermo_scene.yaml"
            100 3 3 0 "1 day"
    LABELS regression mpi TIMEOUT 120)
endif()

# The same parallel tests in the serial build (or without mpirun): one rank.
if(NOT TARGET test_parallel_mpi)
  add_executable(test_parallel_mpi test_parallel_mpi.cpp)
  target_link_libraries(test_parallel_mpi PRIVATE floes_parallel GTest::gtest)
endif()
add_test(NAME parallel_serial COMMAND test_parallel_mpi)
set_tests_properties(parallel_serial PROPERTIES LABELS "unit" TIMEOUT 60)

# Model::stage_times (serial).
add_floes_test(test_stage_times SOURCES test_stage_times.cpp DEPS floes_driver floes_model
  LABELS unit TIMEOUT 60)
