// Registers the `timeout` condition; its definition is in timeout.h.
#include "timeout.h"

PBS_REGISTER_PLUGIN(pbs::conditions::Timeout, "timeout")
