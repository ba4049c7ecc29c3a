vppsim_layer(vppsim_io vppsim_analysis tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
# Distributed sweeps (io/sweep_mpi.cpp) when the top level found MPI.
if(MPI_C_FOUND)
  target_link_libraries(vppsim_io PUBLIC MPI::MPI_C)
  target_compile_definitions(vppsim_io PRIVATE VPPSIM_WITH_MPI)
endif()
