// Registers the `shoot` condition; its definition is in shoot.h.
#include "shoot.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Shoot, "shoot")
