add_executable(vppsim_bench bench_hop.cpp)
target_link_libraries(vppsim_bench PRIVATE vppsim_io benchmark::benchmark)
