// Registers the `transition_pass` condition; its definition is in transition_pass.h.
#include "transition_pass.h"

PBS_REGISTER_PLUGIN(pbs::conditions::TransitionPass, "transition_pass")
