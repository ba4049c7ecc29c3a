// The vppsim command line as a function of libvppsim, so that the `vppsim`
// executable is only app/main.cpp and every law, built in or loaded from a
// plugin, lives in the one shared library (docs/architecture.md, "The shared
// library and the SDK").
#pragma once

#include "bodies/export.h"

namespace vppsim {

// Parses argv, runs the subcommand and returns the exit status (app/cli.cpp
// lists the subcommands and the statuses).
VPPSIM_API int cliMain(int argc, char** argv);

}  // namespace vppsim
