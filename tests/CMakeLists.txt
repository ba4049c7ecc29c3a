find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(vppsim_tests ${test_sources})
target_link_libraries(vppsim_tests PRIVATE vppsim_io GTest::gtest GTest::gtest_main)
target_compile_definitions(vppsim_tests PRIVATE
  VPPSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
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
