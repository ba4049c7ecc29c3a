add_executable(vppsim_bench bench_hop.cpp)
target_link_libraries(vppsim_bench PRIVATE vppsim_output benchmark::benchmark)
target_compile_definitions(vppsim_bench PRIVATE VPPSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
