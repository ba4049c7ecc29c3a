find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(vppsim_tests ${test_sources})
target_link_libraries(vppsim_tests PRIVATE vppsim_output GTest::gtest GTest::gtest_main)
target_compile_definitions(vppsim_tests PRIVATE
  VPPSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  VPPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VPPSIM_BINARY="$<TARGET_FILE:vppsim>")
add_dependencies(vppsim_tests vppsim)
gtest_discover_tests(vppsim_tests DISCOVERY_TIMEOUT 60)

# Every bundled scenario is a test: `vppsim check` runs it and evaluates its
# <expect> elements.
file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.xml)
foreach(scenario ${scenario_files})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.${name} COMMAND vppsim check ${scenario})
endforeach()

# The long studies (full maps, minutes to hours) are not run in the tests;
# each is read and validated, grid point by grid point.
file(GLOB study_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/studies/*.xml)
foreach(study ${study_files})
  get_filename_component(name ${study} NAME_WE)
  add_test(NAME study.${name} COMMAND vppsim validate ${study})
endforeach()

# The coarse version of the flight-gain claims map (issue 20): its omega
# axis cut to 2 of 13 values, the expectations checked (a few seconds).
add_test(NAME study.xtslip-flight-gain-claims.coarse
  COMMAND vppsim check ${PROJECT_SOURCE_DIR}/scenarios/studies/xtslip-flight-gain-claims.xml
    --set "sweep/parameter@values=28rad/s 40rad/s")

# Every shell block of docs/tutorial.md runs, in order, as a new user would.
add_test(NAME tutorial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh
  ${PROJECT_SOURCE_DIR}/docs/tutorial.md $<TARGET_FILE:vppsim>)

# A distributed sweep on 2 local MPI processes writes the single process's
# sweep.csv, and resumes under MPI (docs/distributed-sweeps.md). The CI runs
# as root, which Open MPI refuses unless told.
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME sweep.mpi_two_processes
    COMMAND ${CMAKE_COMMAND} -DVPPSIM=$<TARGET_FILE:vppsim> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
      -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/tslip-fig4-fp-map.xml -DSET=sweep/parameter@steps=4 -DPOINTS=20
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mpi-sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.cmake)
  set_tests_properties(sweep.mpi_two_processes PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# Every include points down the layers (docs/architecture.md), and the plain
# ones reach no Simbody; the check refuses a fixture tree whose study/
# includes from output/, and one whose scenario/ reaches Simbody.
add_test(NAME layers COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layers.refuses_upward_include
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_CURRENT_SOURCE_DIR}/layers_upward)
set_tests_properties(layers.refuses_upward_include PROPERTIES WILL_FAIL TRUE)
add_test(NAME layers.refuses_simbody_in_the_reader
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_CURRENT_SOURCE_DIR}/layers_simbody)
set_tests_properties(layers.refuses_simbody_in_the_reader PROPERTIES WILL_FAIL TRUE)

# Test plugins (tests/plugins/), built against the build tree's libvppsim as
# an out-of-tree plugin is against an installed one; test_plugins.cpp loads
# them. hold_trunk is built twice, so that loading both is a name clash.
foreach(plugin hold_trunk other_api no_entry unnamespaced)
  add_library(test_plugin_${plugin} MODULE plugins/${plugin}.cpp)
endforeach()
add_library(test_plugin_hold_trunk_again MODULE plugins/hold_trunk.cpp)
foreach(plugin hold_trunk hold_trunk_again other_api no_entry unnamespaced)
  target_link_libraries(test_plugin_${plugin} PRIVATE vppsim_lib)
  add_dependencies(vppsim_tests test_plugin_${plugin})
  string(TOUPPER ${plugin} upper)
  target_compile_definitions(vppsim_tests PRIVATE TEST_PLUGIN_${upper}="$<TARGET_FILE:test_plugin_${plugin}>")
endforeach()

# The SDK as a researcher meets it: `cmake --install` into a prefix in the
# build tree, the out-of-tree example (examples/plugin/) configured and built
# against it with find_package(vppsim), its scenario and sweep run through
# the installed vppsim (docs/plugins.md). Installing reuses what is built.
add_test(NAME plugin.example_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_example_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plugin-example)
set_tests_properties(plugin.example_out_of_tree PROPERTIES TIMEOUT 300)

# The .deb: Debian's runtime packages as its dependencies, and its vppsim,
# unpacked, runs the default job (tests/deb_package_test.sh).
add_test(NAME package.deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/deb-package)
set_tests_properties(package.deb PROPERTIES TIMEOUT 300)

# The Python module (python/, docs/python.md): its pytest suite against the
# command line, and every ```python block of docs/python.md in order. Any
# nonzero exit fails, pytest's 5 ("no tests collected") included.
if(VPPSIM_BUILD_PYTHON)
  set(python_env ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
    VPPSIM_BINARY=$<TARGET_FILE:vppsim> VPPSIM_TEST_PLUGIN=$<TARGET_FILE:test_plugin_hold_trunk>
    PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
  add_test(NAME python.pytest
    COMMAND ${python_env} ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.doc
    COMMAND ${python_env} bash ${CMAKE_CURRENT_SOURCE_DIR}/run_python_doc.sh ${PROJECT_SOURCE_DIR}/docs/python.md
      ${PYTHON_EXECUTABLE})
endif()
