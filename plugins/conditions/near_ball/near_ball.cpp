// Registers the `near_ball` condition; its definition is in near_ball.h.
#include "near_ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::NearBall, "near_ball")
