// The vppsim executable: the command line lives in libvppsim (app/cli.h), so
// that a plugin law loaded at run time links against the same library.
#include "app/cli.h"

int main(int argc, char** argv) { return vppsim::cliMain(argc, argv); }
