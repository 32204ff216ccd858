// The default pass formula: eq 7.2-7.3 on the line between two of our robots (line_formula.h).
#include "../line_formula.h"

PBS_REGISTER_PLUGIN(pbs::formulas::LineFormula<true>, "pass_probability")
