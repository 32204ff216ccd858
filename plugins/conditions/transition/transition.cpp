// Registers the `transition` condition; its definition is in transition.h.
#include "transition.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Transition, "transition")
