// The default goal formula: eq 7.2-7.3 on the line from the shooter to the centre of the
// opponent goal, with its own parameters (line_formula.h).
#include "../line_formula.h"

PBS_REGISTER_PLUGIN(pbs::formulas::LineFormula<false>, "goal_probability")
