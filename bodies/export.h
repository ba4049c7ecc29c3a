// VPPSIM_API marks what libvppsim exports. The library is built with hidden
// visibility, so that only the SDK a plugin law links against (the headers
// <vppsim/plugin.h> includes, docs/plugins.md) and the command line's entry
// are part of its binary interface; everything else may change between
// releases without breaking a plugin. On Linux one attribute serves both the
// library and its users.
#pragma once

#define VPPSIM_API __attribute__((visibility("default")))
