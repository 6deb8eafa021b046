# Parallel runs: a communicator with an MPI backend (when MPI is found and FLOES_WITH_MPI is
# on) and a serial backend behind the same API; reproducible sums; element decomposition.
floes_add_module(parallel
  SOURCES comm.cpp exact_sum.cpp slot_sums.cpp decomposition.cpp
  DEPS floes_core)
if(FLOES_WITH_MPI AND TARGET MPI::MPI_CXX)
  target_link_libraries(floes_parallel PUBLIC MPI::MPI_CXX)
  target_compile_definitions(floes_parallel PRIVATE FLOES_HAVE_MPI=1)
endif()
