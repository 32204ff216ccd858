// Registers the `ball` condition; its definition is in ball.h.
#include "ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Ball, "ball")
