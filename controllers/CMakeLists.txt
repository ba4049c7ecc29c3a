vppsim_layer(vppsim_controllers vppsim_bodies)
# The plugin loader (plugins.cpp) opens libraries with dlopen.
target_link_libraries(vppsim_controllers PUBLIC ${CMAKE_DL_LIBS})
