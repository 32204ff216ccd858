// Registers the `lpass` condition; its definition is in lpass.h.
#include "lpass.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Lpass, "lpass")
