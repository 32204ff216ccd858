#include "map_calls.h"

#include <cmath>

#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"

namespace pbs::detail {
namespace {

constexpr double kFarthest_m = 1e6;

bool Usable(double v) {
  return std::isfinite(v) && std::abs(v) < kFarthest_m;
}

}  // namespace

bool PlaceStamps(PluginFaults* faults, const std::string& name, const sdk::BaseMap& map,
                 const sdk::MapContext& ctx, const sdk::Params& params,
                 std::vector<sdk::Placement>& out) {
  out.clear();
  if (!Contain(faults, name, "Placements", [&] { map.Placements(ctx, params, out); })) {
    out.clear();
    return false;
  }
  for (const sdk::Placement& p : out) {
    if (Usable(p.centre.x) && Usable(p.centre.y) && std::isfinite(p.scale)) continue;
    ReportFault(faults, name, "Placements",
                "returned a stamp at (" + FormatNumber(p.centre.x) + ", " +
                    FormatNumber(p.centre.y) + ") with scale " + FormatNumber(p.scale) +
                    ", not finite numbers within 1e6 m");
    out.clear();
    return false;
  }
  return true;
}

bool FillWholeField(PluginFaults* faults, const std::string& name, const sdk::BaseMap& map,
                    bool rule, const sdk::MapContext& ctx, const sdk::Params& params,
                    sdk::MapView out) {
  if (!Contain(faults, name, "FillField", [&] { map.FillField(ctx, params, out); })) return false;
  const sdk::GridSpec& grid = *out.grid;
  for (int i = 0, n = grid.size(); i < n; ++i) {
    const float v = out.data[i];
    if (std::isfinite(v) && (!rule || (v >= 0.0f && v <= 1.0f))) continue;
    const sdk::Vec2 at = grid.CellCentre(i);
    ReportFault(
        faults, name, "FillField",
        "wrote " + FormatNumber(v) + " at (" + FormatNumber(at.x) + ", " + FormatNumber(at.y) +
            "), " +
            (std::isfinite(v) ? "outside [0, 1], the range of a rule" : "not a finite number"));
    return false;
  }
  return true;
}

std::string StampRadiusProblem(double radius_m) {
  if (std::isfinite(radius_m) && radius_m > 0 && radius_m < kFarthest_m) return "";
  return "returned " + FormatNumber(radius_m) + ", not in (0, 1e6) m";
}

}  // namespace pbs::detail
