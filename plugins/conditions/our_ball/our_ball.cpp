// Registers the `our_ball` condition; its definition is in our_ball.h.
#include "our_ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::OurBall, "our_ball")
