vppsim_layer(vppsim_io vppsim_analysis tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
