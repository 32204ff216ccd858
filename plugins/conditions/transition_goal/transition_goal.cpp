// Registers the `transition_goal` condition; its definition is in transition_goal.h.
#include "transition_goal.h"

PBS_REGISTER_PLUGIN(pbs::conditions::TransitionGoal, "transition_goal")
