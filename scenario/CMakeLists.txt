vppsim_layer(vppsim_scenario vppsim_analysis tinyxml2::tinyxml2)
