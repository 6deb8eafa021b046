# The implicit ocean-drag half kick: the quartic solver against a long-double reference solve
# of the same backward-Euler equation, the Newton solver, every instruction-set level.
add_floes_test(test_ocean_kick SOURCES test_ocean_kick.cpp DEPS floes_forcing LABELS unit TIMEOUT 60)

# floes_bench_kick: ns per element-kick of the Newton and quartic solvers on arctic_basin-like
# inputs (docs/results/kick.md; a plain program, not a test).
add_executable(floes_bench_kick bench_kick.cpp)
target_link_libraries(floes_bench_kick PRIVATE floes_options floes_forcing)
