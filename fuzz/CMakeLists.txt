# libFuzzer target of the scenario reader (fuzz_scenario.cpp), clang only.
# tools/fuzz.sh configures a build with the whole project instrumented for
# coverage and the sanitizers, builds this target and runs it; configured by
# hand without those flags, only this file is instrumented and the fuzzer
# sees no coverage of the reader.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "VPPSIM_FUZZ needs clang (libFuzzer), the compiler is ${CMAKE_CXX_COMPILER_ID}: "
                  "fuzz_scenario is not built; tools/fuzz.sh configures clang")
  return()
endif()

add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE vppsim_output)
target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined
                                             -fno-sanitize-recover=all)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer,address,undefined)
