// The vppsim executable: the command line lives in libvppsim (app/cli.h), so
// that everything else links against the same library (app/CMakeLists.txt).
#include "app/cli.h"

int main(int argc, char** argv) { return vppsim::cliMain(argc, argv); }
