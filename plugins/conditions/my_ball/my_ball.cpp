// Registers the `my_ball` condition; its definition is in my_ball.h.
#include "my_ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::MyBall, "my_ball")
