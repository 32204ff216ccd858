// The tabs of the window, F1 to F5 and F7 in this order (F6 closes the window, Table 8). Each
// lives in its own file under gui/src/.
#pragma once

#include "pbs/gui/main_window.h"

namespace pbs::gui {

/// F1 (8.1.1): the match on the field, the score top-right, game time and state, and the local
/// RefBox buttons (every command, for either team) that go through the RefBox protocol.
Tab* MakeGameTab(Controller& controller);
/// F2 (8.1.2): the game tree and the selected robot's player tree, active path in pink.
Tab* MakeStrategyTab(Controller& controller);
/// F3 (8.1.3): the selected robot's heat map, any player state, a trackbar per weight, save.
Tab* MakeHeatMapTab(Controller& controller);
/// F4 (8.1.4): markers, skill buttons and keys, PID trackbars over the debug channel.
Tab* MakeSkillsTab(Controller& controller);
/// F5 (issue 10, seed 9.2): packet rate, loss and duplicates, battery per robot and the tick
/// time per stage over time, live and in replay; charts exported as PNG (plots_tab.h).
Tab* MakePlotsTab(Controller& controller);
/// F7 (8.1.5): every robot's cameras over the vision service, five selectors (vision_tab.h).
Tab* MakeVisionTab(Controller& controller);

}  // namespace pbs::gui
