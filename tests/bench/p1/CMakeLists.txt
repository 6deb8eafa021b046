# Benchmark P1 driver (run by scripts/bench_p1.sh next to LAMMPS); only a tiny smoke test here.
add_executable(bench_p1 bench_p1.cpp)
target_link_libraries(bench_p1 PRIVATE floes_options floes_contact floes_neighbors
  floes_integrator floes_elements floes_core CLI11::CLI11)
add_floes_script_test(bench_p1_smoke
  COMMAND bench_p1 --synthetic 40 --steps 200 --reps 1
  LABELS bench TIMEOUT 60)
