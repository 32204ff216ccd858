// Registers the `in_path` condition; its definition is in in_path.h.
#include "in_path.h"

PBS_REGISTER_PLUGIN(pbs::conditions::InPath, "in_path")
