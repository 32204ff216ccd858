#include "pbs/core/formation.h"

#include <cmath>

#include "pbs/core/error.h"
#include "pbs/core/json.h"

namespace pbs {

Formations LoadFormations(const std::string& path, const sdk::Field& field) {
  const Json doc = LoadJsonFile(path);
  JsonObject o(doc, path, "");
  Formations f;
  JsonObject all = o.Object("formations");
  if (all.Keys().size() > kMaxFormations)
    o.Fail("formations", std::to_string(all.Keys().size()) + " formations are more than the " +
                             std::to_string(kMaxFormations) + " a file may hold");
  for (const auto& name : all.Keys()) {
    JsonObject fo = all.Object(name);
    Formation formation;
    formation.name = name;
    formation.description = fo.String("description", "");
    const Json& zones = fo.Get("zones");
    if (!zones.is_array() || zones.empty()) fo.Fail("zones", "expected a non-empty array of zones");
    // Zones go to field robots one each, by the Hungarian algorithm (cubic in the zones) every
    // tick: more zones than a team has robots would only cost time.
    if (zones.size() > kMaxZones)
      fo.Fail("zones", std::to_string(zones.size()) + " zones are more than the " +
                           std::to_string(kMaxZones) +
                           " a formation may have (one per field robot)");
    for (std::size_t i = 0; i < zones.size(); ++i) {
      JsonObject z(zones[i], path, JoinPointer(fo.PointerTo("zones"), i));
      Zone zone;
      zone.name = z.String("name", "zone " + std::to_string(i + 1));
      zone.centre = {z.Number("x"), z.Number("y")};
      if (!field.Inside(zone.centre))
        z.Fail("x", "zone (" + FormatNumber(zone.centre.x) + ", " + FormatNumber(zone.centre.y) +
                        ") m is outside the field");
      z.Finish();
      formation.zones.push_back(zone);
    }
    fo.Finish();
    f.all[name] = formation;
  }
  std::vector<std::string> names;
  for (const auto& [name, _] : f.all) names.push_back(name);
  f.offensive = o.String("offensive");
  if (!f.all.count(f.offensive))
    o.Fail("offensive", "no formation '" + f.offensive + "'" + DidYouMean(f.offensive, names));
  f.defensive = o.String("defensive");
  if (!f.all.count(f.defensive))
    o.Fail("defensive", "no formation '" + f.defensive + "'" + DidYouMean(f.defensive, names));
  o.Finish();
  return f;
}

Formations DefaultFormations() {
  Formations f;
  f.all["diamond_offensive"] = {
      "diamond_offensive",
      "offence",
      {{"back", {-4, 0}}, {"left", {1, 3.5}}, {"right", {1, -3.5}}, {"front", {6, 0}}}};
  f.all["diamond_defensive"] = {
      "diamond_defensive",
      "defence",
      {{"back", {-8, 0}}, {"left", {-5, 3}}, {"right", {-5, -3}}, {"front", {-1.5, 0}}}};
  f.offensive = "diamond_offensive";
  f.defensive = "diamond_defensive";
  return f;
}

}  // namespace pbs
