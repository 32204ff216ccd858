// Registers the `friend_ball` condition; its definition is in friend_ball.h.
#include "friend_ball.h"

PBS_REGISTER_PLUGIN(pbs::conditions::FriendBall, "friend_ball")
