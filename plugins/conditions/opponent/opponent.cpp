// Registers the `opponent` condition; its definition is in opponent.h.
#include "opponent.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Opponent, "opponent")
