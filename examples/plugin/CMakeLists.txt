# A plugin law for vppsim in a project of its own: built against an
# installed vppsim (cmake --install, or the .deb), never inside its tree.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/vppsim/is/installed
#   cmake --build build
#   vppsim --plugin build/lab_trunk_pd.so run trunk_pd.xml
#
# docs/plugins.md walks through it.
cmake_minimum_required(VERSION 3.18)
project(lab_trunk_pd VERSION 1.0 LANGUAGES CXX)

find_package(vppsim 0.1 CONFIG REQUIRED)

# A module: loaded with dlopen, never linked. No "lib" prefix, so that the
# file is named as the plugin is.
add_library(lab_trunk_pd MODULE trunk_pd.cpp)
target_link_libraries(lab_trunk_pd PRIVATE vppsim::vppsim)
# Only the entry point need be visible (VPPSIM_PLUGIN exports it).
set_target_properties(lab_trunk_pd PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(lab_trunk_pd PRIVATE LAB_TRUNK_PD_VERSION="${PROJECT_VERSION}")
