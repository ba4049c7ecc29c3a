// A fixture of the layers check: a bodies header that includes Simbody.
#pragma once

#include <Simbody.h>
