find_package(Threads REQUIRED)
vppsim_layer(vppsim_study vppsim_scenario Threads::Threads)
# Distributed sweeps (study/sweep_mpi.cpp) when the top level found MPI.
if(MPI_C_FOUND)
  target_link_libraries(vppsim_study PUBLIC MPI::MPI_C)
  target_compile_definitions(vppsim_study PRIVATE VPPSIM_WITH_MPI)
endif()
