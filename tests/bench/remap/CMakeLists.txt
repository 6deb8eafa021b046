# Remap benchmark: the element -> grid sums (RemapWeights::to_grid: exact fixed-point sums,
# the same bits on any number of ranks) against a plain floating-point sparse product over the
# same weights in the same run; under mpirun each rank sums its own block. Only a smoke run here.
add_executable(bench_remap bench_remap.cpp)
target_link_libraries(bench_remap PRIVATE floes_remap floes_parallel floes_grid floes_elements
  floes_core)
add_floes_script_test(bench_remap_smoke
  COMMAND bench_remap 20000 2 2
  LABELS bench TIMEOUT 60)
