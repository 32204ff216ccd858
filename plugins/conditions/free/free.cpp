// Registers the `free` condition; its definition is in free.h.
#include "free.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Free, "free")
