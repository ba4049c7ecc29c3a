add_executable(vppsim main.cpp)
target_link_libraries(vppsim PRIVATE vppsim_output CLI11::CLI11)
# The bundled scenarios, so `vppsim` with no arguments finds its default.
target_compile_definitions(vppsim PRIVATE VPPSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
