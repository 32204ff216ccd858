// Registers the `pass` condition; its definition is in pass.h.
#include "pass.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Pass, "pass")
