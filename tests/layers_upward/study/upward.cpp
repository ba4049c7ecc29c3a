// A fixture of the layers check (tools/check_layers.sh): the study layer
// including from the output layer above it, which the check must refuse.
#include "output/results.h"
