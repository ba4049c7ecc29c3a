# The Python module vppsim (docs/python.md): the package python/vppsim/ and
# its extension _core, the pybind11 binding of libvppsim's embedding
# interface (app/embed.h). In the build tree both are in build/python/vppsim,
# so PYTHONPATH=build/python imports it; `cmake --install` puts them in
# P/lib/python3/dist-packages/vppsim, where Debian's /usr/bin/python3 looks
# under /usr (and PYTHONPATH=P/lib/python3/dist-packages finds them under
# another prefix P).
pybind11_add_module(vppsim_python core_module.cpp)
target_link_libraries(vppsim_python PRIVATE vppsim_lib)
target_include_directories(vppsim_python PRIVATE ${PROJECT_SOURCE_DIR})
set(module_dir ${CMAKE_CURRENT_BINARY_DIR}/vppsim)
set(install_dir lib/python3/dist-packages/vppsim)
# From P/lib/python3/dist-packages/vppsim to P/lib, where libvppsim is.
file(RELATIVE_PATH to_lib ${CMAKE_INSTALL_PREFIX}/${install_dir} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(vppsim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${module_dir}
  INSTALL_RPATH "$ORIGIN/${to_lib}")
# The pure-Python part is copied next to the extension at every build, so
# the build tree's package is always the source's.
add_custom_command(TARGET vppsim_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vppsim/__init__.py
          ${module_dir}/__init__.py)
install(TARGETS vppsim_python LIBRARY DESTINATION ${install_dir})
install(FILES vppsim/__init__.py DESTINATION ${install_dir})
