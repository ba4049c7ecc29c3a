// A test library that is no vppsim plugin: it loads, but has no entry point.
extern "C" __attribute__((visibility("default"))) int not_a_vppsim_plugin() { return 0; }
