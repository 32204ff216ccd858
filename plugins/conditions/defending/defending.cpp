// Registers the `defending` condition; its definition is in defending.h.
#include "defending.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Defending, "defending")
