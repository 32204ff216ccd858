// Anchor of the statically linked built-in base maps (pbs::maps); see maps/CMakeLists.txt.
#include "pbs/sdk/plugin.h"
