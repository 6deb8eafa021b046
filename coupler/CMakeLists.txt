# The coupling API (ARCHITECTURE "Interfaces users see", docs/user-guide-coupling.md):
#   floes_coupler  C++ class floes::Bmi (include/floes/bmi.hpp), CSDMS BMI 2.0 function set
#   floes_c        C interface (include/floes.h) with an opaque handle and error codes
#   floes_fortran  Fortran module floes_mod over floes_c (iso_c_binding), when a Fortran
#                  compiler is found
# and the examples that couple floes to a slab ocean from C++ and from Fortran.

floes_add_module(coupler
  SOURCES src/bmi.cpp
  DEPS floes_driver floes_model floes_core)
target_include_directories(floes_coupler PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")

add_library(floes_c STATIC src/floes_c.cpp)
target_link_libraries(floes_c PUBLIC floes_coupler)
target_include_directories(floes_c PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")

# The examples' ocean arithmetic must round identically in C++ and Fortran: no fused
# multiply-add contraction in either.
set(FLOES_EXAMPLE_FP_FLAGS -ffp-contract=off)

add_executable(floes_couple_cxx examples/couple_slab_ocean.cpp)
target_link_libraries(floes_couple_cxx PRIVATE floes_coupler)
target_compile_options(floes_couple_cxx PRIVATE ${FLOES_EXAMPLE_FP_FLAGS})

# Fortran: enabled here so that a build without a Fortran compiler still has the C and C++
# interfaces.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  set(FLOES_HAVE_FORTRAN ON CACHE INTERNAL "floes_mod and the Fortran example are built")
  add_library(floes_fortran STATIC fortran/floes_mod.f90)
  set_target_properties(floes_fortran PROPERTIES
    Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fortran_modules")
  target_include_directories(floes_fortran PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/fortran_modules")
  target_compile_options(floes_fortran PRIVATE -std=f2008 -Wall -Wno-maybe-uninitialized)
  # Link only: the C++ compile options of floes_c are not for the Fortran compiler.
  target_link_libraries(floes_fortran PUBLIC $<LINK_ONLY:floes_c>)

  add_executable(floes_couple_f90 examples/couple_slab_ocean.f90)
  target_link_libraries(floes_couple_f90 PRIVATE floes_fortran)
  target_compile_options(floes_couple_f90 PRIVATE ${FLOES_EXAMPLE_FP_FLAGS} -Wall)
  set_target_properties(floes_couple_f90 PROPERTIES LINKER_LANGUAGE CXX)
else()
  set(FLOES_HAVE_FORTRAN OFF CACHE INTERNAL "floes_mod and the Fortran example are built")
  message(STATUS "floes: no Fortran compiler found; floes_mod and the Fortran example are skipped")
endif()
