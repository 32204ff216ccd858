// Internal: the base-map calls the heat-map engine makes every tick, contained (plugin_faults.h)
// and checked, in a translation unit of their own (heat_map.cpp is built with finite math, so
// it could not test a plugin's values for NaN itself).
#pragma once

#include <string>
#include <vector>

#include "pbs/sdk/base_map.h"

namespace pbs {
class PluginFaults;
}

namespace pbs::detail {

/// map.Placements() into `out` (cleared first). False, with `out` empty and a fault reported,
/// when it throws or places a stamp whose centre or scale is not a finite number (or a centre
/// farther than 1e6 m from the field's): the map then places nothing this time.
bool PlaceStamps(PluginFaults* faults, const std::string& name, const sdk::BaseMap& map,
                 const sdk::MapContext& ctx, const sdk::Params& params,
                 std::vector<sdk::Placement>& out);

/// map.FillField() into `out`. False, with a fault reported, when it throws or writes a value
/// that is not finite (or, for a rule, outside [0, 1]): the caller then uses none of `out`.
bool FillWholeField(PluginFaults* faults, const std::string& name, const sdk::BaseMap& map,
                    bool rule, const sdk::MapContext& ctx, const sdk::Params& params,
                    sdk::MapView out);

/// "" when a stamp radius is a number in (0, 1e6) m, else what is wrong with it (tested here,
/// outside the engine's finite math, so that NaN is caught).
std::string StampRadiusProblem(double radius_m);

}  // namespace pbs::detail
