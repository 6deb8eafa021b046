# Hopkins bonds (PHYSICS §4, §5): bond table, the hopkins contact model and its kernels,
# the hertz lab contact, the hexagonal-lattice calibration and its numerical test.
floes_add_module(bonds
  SOURCES
    bond_table.cpp
    hopkins_contact.cpp
    lattice.cpp
    calibrate.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../contact/calibration.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../contact/hertz.cpp
  DEPS floes_elements floes_core)
# sqrt without the errno branch (floes reads neither errno nor FP traps), as floes_contact
target_compile_options(floes_bonds PRIVATE -fno-math-errno -fno-trapping-math)

# floes_calibrate: effective modulus and Poisson ratio of a bonded packing (docs/science-bonds.md)
add_executable(floes_calibrate calibrate_main.cpp)
target_link_libraries(floes_calibrate PRIVATE floes_bonds CLI11::CLI11)

# floes_bench_hopkins: cost of the hopkins contact passes (P2 building block; not a test)
add_executable(floes_bench_hopkins bench_hopkins.cpp)
target_link_libraries(floes_bench_hopkins PRIVATE floes_bonds CLI11::CLI11)
