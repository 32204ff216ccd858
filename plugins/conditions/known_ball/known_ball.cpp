// Registers the `known_ball` condition; its definition is in known_ball.h.
#include "known_ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::KnownBall, "known_ball")
