# Hopkins bonds (PHYSICS §4, §5): bond table, the hopkins contact model and its kernels,
# the hertz lab contact, the hexagonal-lattice calibration and its numerical test.
floes_add_module(bonds
  SOURCES
    bond_table.cpp
    hopkins_contact.cpp
    sincos_block.cpp
    lattice.cpp
    calibrate.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../contact/calibration.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../contact/hertz.cpp
  DEPS floes_elements floes_parallel floes_core)
# sqrt without the errno branch (floes reads neither errno nor FP traps), as floes_contact
target_compile_options(floes_bonds PRIVATE -fno-math-errno -fno-trapping-math)
# The bond mechanics and the element sincos are compiled for the x86-64 baseline, AVX2 and
# AVX-512 (neighbors/isa.hpp), the level chosen at run time from the CPU. OFF: the baseline only.
option(FLOES_BOND_DISPATCH "AVX2/AVX-512 instances of the hopkins bond pass, chosen at run time" ON)
if(NOT FLOES_BOND_DISPATCH)
  target_compile_definitions(floes_bonds PRIVATE FLOES_NO_DISPATCH)
endif()
# No fused multiply-add contraction: every level then performs the same IEEE operations in the
# same order, and results are the same bits on every x86-64 CPU (test_bond_repro). ON lets the
# compiler fuse a * b + c where the CPU has FMA: results then depend on the CPU.
option(FLOES_BOND_FP_CONTRACT "allow FMA contraction in the bond pass (results differ across CPUs)" OFF)
if(FLOES_BOND_FP_CONTRACT)
  target_compile_options(floes_bonds PRIVATE -ffp-contract=fast)
else()
  target_compile_options(floes_bonds PRIVATE -ffp-contract=off)
endif()

# floes_calibrate: effective modulus and Poisson ratio of a bonded packing (docs/science-bonds.md)
add_executable(floes_calibrate calibrate_main.cpp)
target_link_libraries(floes_calibrate PRIVATE floes_bonds CLI11::CLI11)

# floes_bench_hopkins: benchmark P2 on DEMSI's bonded plate (docs/results/p2.md; not a test)
add_executable(floes_bench_hopkins bench_hopkins.cpp)
target_link_libraries(floes_bench_hopkins PRIVATE floes_bonds CLI11::CLI11)
