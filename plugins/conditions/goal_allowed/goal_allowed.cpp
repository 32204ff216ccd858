// Registers the `goal_allowed` condition; its definition is in goal_allowed.h.
#include "goal_allowed.h"

PBS_REGISTER_PLUGIN(pbs::conditions::GoalAllowed, "goal_allowed")
