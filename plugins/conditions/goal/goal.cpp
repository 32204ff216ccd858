// Registers the `goal` condition; its definition is in goal.h.
#include "goal.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Goal, "goal")
