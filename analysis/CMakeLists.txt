find_package(Threads REQUIRED)
vppsim_layer(vppsim_analysis vppsim_events Threads::Threads)
