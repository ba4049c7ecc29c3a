vppsim_layer(vppsim_bodies SimTKsimbody Eigen3::Eigen)
