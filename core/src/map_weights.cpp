#include "pbs/core/map_weights.h"

namespace pbs {

MapWeights ReadMapWeights(const Json& object, const std::string& file, const std::string& pointer,
                          const HeatMapEngine& engine) {
  if (!object.is_object())
    JsonFail(file, pointer,
             "expected an object of base map -> weight, got " + JsonTypeName(object));
  std::vector<WeightEntry> entries;
  for (auto it = object.begin(); it != object.end(); ++it) {
    WeightEntry e;
    e.map = it.key();
    e.pointer = JoinPointer(pointer, it.key());
    e.weight = ExpectNumber(it.value(), file, e.pointer);
    entries.push_back(std::move(e));
  }
  return engine.MakeWeights(entries, file);
}

std::vector<PlayerStateWeights> LoadWeightsFile(const std::string& path,
                                                const HeatMapEngine& engine) {
  const Json doc = LoadJsonFile(path);
  if (!doc.is_object())
    JsonFail(path, "", "expected an object of player state -> weights, got " + JsonTypeName(doc));
  std::vector<PlayerStateWeights> table;
  for (auto it = doc.begin(); it != doc.end(); ++it)
    table.push_back(
        {it.key(), ReadMapWeights(it.value(), path, JoinPointer("", it.key()), engine)});
  return table;
}

const MapWeights* FindWeights(const std::vector<PlayerStateWeights>& table,
                              const std::string& state) {
  for (const auto& e : table)
    if (e.state == state) return &e.weights;
  return nullptr;
}

}  // namespace pbs
