# Work–precision sweeps (scripts/work_precision.sh runs them and plots docs/results/wp_*)
# and the cost-switch benchmark (docs/results/cost_switches.md). Benchmarks, not tests:
# each prints CSV; no CTest registration beyond a tiny smoke run.
add_executable(wp_bench wp_bench.cpp)
target_link_libraries(wp_bench PRIVATE floes_options floes_driver floes_model)
add_executable(cost_switches cost_switches.cpp)
target_link_libraries(cost_switches PRIVATE floes_options floes_model)
add_floes_script_test(wp_bench_smoke
  COMMAND "$<TARGET_FILE:wp_bench>" stefan --repeat 1
  LABELS bench TIMEOUT 120)
# A scene through the Model with per-interval state, budget closure and stage times (R3 long
# runs, P3 SYPD: scripts/bench_p3.sh).
add_executable(scene_run scene_run.cpp)
target_link_libraries(scene_run PRIVATE floes_options floes_driver floes_model)
# The seasonal cycle and slab-ocean heat budget of arctic_basin, month by month
# (docs/results/arctic_seasons.md).
add_executable(arctic_seasons arctic_seasons.cpp)
target_link_libraries(arctic_seasons PRIVATE floes_options floes_driver floes_model)
# The grid fields of one arctic_basin run, for the analysis of its grid error
# (scripts/wp_arctic_analysis.py).
add_executable(arctic_fields arctic_fields.cpp)
target_link_libraries(arctic_fields PRIVATE floes_options floes_driver floes_model)
