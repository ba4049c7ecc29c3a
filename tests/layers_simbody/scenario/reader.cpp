// A fixture of the layers check (tools/check_layers.sh): a scenario file
// whose include chain reaches Simbody, which the check must refuse.
#include "bodies/engine_model.h"
