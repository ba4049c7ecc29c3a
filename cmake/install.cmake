# What `cmake --install build --prefix P` puts where, and the .deb of
# `cpack -G DEB` (docs/plugins.md, README "Install"):
#   P/bin/vppsim, P/lib/libvppsim.so.0 (the executable finds the library and
#   ../share/vppsim/scenarios from its own place, so the prefix can move),
#   P/include/vppsim/ the SDK (plugin.h and the headers it includes),
#   P/lib/cmake/vppsim/ the package of find_package(vppsim CONFIG),
#   P/share/vppsim/scenarios/, P/share/doc/vppsim/, and the Python module in
#   P/lib/python3/dist-packages/vppsim/ (python/CMakeLists.txt).
include(CMakePackageConfigHelpers)

install(TARGETS vppsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS vppsim_lib EXPORT vppsimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The SDK: <vppsim/plugin.h> and what it includes, at their paths in this
# tree. Nothing else is public.
install(FILES controllers/plugin.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vppsim)
install(FILES controllers/plugin.h controllers/laws.h controllers/law_entry.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vppsim/controllers)
install(FILES bodies/export.h bodies/signals.h bodies/parameters.h bodies/apex_layout.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vppsim/bodies)

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vppsim)
install(EXPORT vppsimTargets NAMESPACE vppsim:: DESTINATION ${package_dir})
file(WRITE ${PROJECT_BINARY_DIR}/vppsimConfig.cmake
  "# find_package(vppsim CONFIG): the target vppsim::vppsim, libvppsim with the SDK headers.\n"
  "include(\"\${CMAKE_CURRENT_LIST_DIR}/vppsimTargets.cmake\")\n")
# 0.x: a new minor version may change the SDK, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vppsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vppsimConfig.cmake ${PROJECT_BINARY_DIR}/vppsimConfigVersion.cmake
  DESTINATION ${package_dir})

install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vppsim/scenarios)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/plugin DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

# The .deb: Debian 12's runtime packages of what libvppsim links, and
# gnuplot for the plots (vppsim runs without it, and says so).
set(CPACK_PACKAGE_NAME vppsim)
set(CPACK_PACKAGE_VENDOR "vppsim")
set(CPACK_PACKAGE_CONTACT "vppsim maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "planar hopping with virtual pivot point posture control, on Simbody")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(deb_depends "libsimbody3.7, libtinyxml2-9, libc6, libstdc++6, libgcc-s1")
if(MPI_C_FOUND)
  string(APPEND deb_depends ", libopenmpi3")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS ${deb_depends})
# The Python module (python/) needs /usr/bin/python3 and numpy; the
# command line runs without them.
if(VPPSIM_BUILD_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot, python3, python3-numpy")
else()
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot")
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
