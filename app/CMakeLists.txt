# libvppsim and the vppsim executable.
#
# The shared library is the objects of every layer (compiled -fPIC with
# hidden visibility, top-level CMakeLists.txt) and the command line
# (cli.cpp); it exports only what VPPSIM_API marks. The layers stay static
# libraries too, for the unit tests, the benchmark and the fuzzer, so an
# upward call still fails to link. The executable is main.cpp alone, so the
# library's state (the law registry) exists once.
find_package(Threads REQUIRED)
set(layer_objects)
foreach(layer bodies controllers forces events sim analysis scenario study output)
  list(APPEND layer_objects $<TARGET_OBJECTS:vppsim_${layer}>)
endforeach()
add_library(vppsim_lib SHARED cli.cpp ${layer_objects})
add_library(vppsim::vppsim ALIAS vppsim_lib)
set_target_properties(vppsim_lib PROPERTIES
  OUTPUT_NAME vppsim EXPORT_NAME vppsim
  VERSION ${PROJECT_VERSION} SOVERSION ${VPPSIM_SOVERSION})
# What the layers link, now linked once by the library.
target_link_libraries(vppsim_lib PRIVATE SimTKsimbody Eigen3::Eigen tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
if(MPI_C_FOUND)
  target_link_libraries(vppsim_lib PRIVATE MPI::MPI_C)
endif()
# The SDK headers include each other by their paths in this tree
# (controllers/law_entry.h): installed under include/vppsim/, that folder
# is on a user's include path.
target_include_directories(vppsim_lib
  PRIVATE ${PROJECT_SOURCE_DIR}
  INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vppsim>)
target_compile_features(vppsim_lib INTERFACE cxx_std_17)

add_executable(vppsim main.cpp)
target_link_libraries(vppsim PRIVATE vppsim_lib)
set_target_properties(vppsim PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The bundled scenarios are found from the executable, at
# ../share/vppsim/scenarios (app/cli.cpp, bundledScenario): in the build
# tree that is a link to the source tree's scenarios/.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/vppsim)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_BINARY_DIR}/share/vppsim/scenarios SYMBOLIC)
