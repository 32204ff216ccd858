#include "pbs/core/play_json.h"

namespace pbs {
namespace {

Json PathToJson(const std::vector<int>& path, const sdk::World& world) {
  Json out = Json::array();
  for (int node : path) out.push_back(PlayNodeToJson(node, world));
  return out;
}

Json EdgeToJson(const PlayGenerator& generator, const sdk::World& world, int from, int to,
                bool reverse, bool explain) {
  const sdk::PlaySummary& s = generator.summary();
  Json e{{"from", PlayNodeToJson(from, world)},
         {"to", PlayNodeToJson(to, world)},
         {"probability", s.Edge(from, to)},
         {"weight", s.Weight(from, to)}};
  if (reverse) {
    e["reverse_probability"] = s.Edge(to, from);
    e["reverse_weight"] = s.Weight(to, from);
  }
  if (explain) {
    std::vector<sdk::Influence> influences;
    generator.Explain(from, to, &influences);
    Json list = Json::array();
    for (const auto& i : influences)
      list.push_back(
          {{"opponent", i.opponent}, {"distance_m", i.distance_m}, {"factor", i.factor}});
    e["influences"] = std::move(list);
  }
  return e;
}

}  // namespace

Json PlayNodeToJson(int node, const sdk::World& world) {
  if (node == sdk::kGoalNode) return "goal";
  return world.team[static_cast<std::size_t>(node)].id;
}

Json PlayToJson(const sdk::PlaySummary& play, const sdk::World& world) {
  if (!play.has_play()) return nullptr;
  return Json{{"path", PathToJson(play.path, world)},
              {"probability", play.probability},
              {"alternative", PathToJson(play.alternative, world)},
              {"alternative_probability", play.alternative_probability},
              {"weight", play.weight},
              {"alternative_weight", play.alternative_weight}};
}

Json EdgesToJson(const PlayGenerator& generator, const sdk::World& world, bool explain) {
  const int n = generator.summary().team_size;
  const bool reverse = !generator.pass_symmetric();
  Json edges = Json::array();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      edges.push_back(EdgeToJson(generator, world, i, j, reverse, explain));
  for (int i = 0; i < n; ++i)
    edges.push_back(EdgeToJson(generator, world, i, sdk::kGoalNode, false, explain));
  return edges;
}

Json FormulaParametersToJson(const PlayFormulas& formulas) {
  Json out = Json::object();
  for (const FormulaInUse* f : {&formulas.pass, &formulas.goal}) {
    Json params = Json::object();
    for (std::size_t i = 0; i < f->params.size(); ++i)
      params[f->params.decls()[i].name] = f->params.values()[i];
    out[f->name] = std::move(params);
  }
  return out;
}

void AddPlayToDecision(const PlayGenerator& generator, const sdk::World& world, bool explain,
                       Json& decision) {
  const sdk::PlaySummary& s = generator.summary();
  decision["holder"] = s.holder >= 0 ? PlayNodeToJson(s.holder, world) : Json(nullptr);
  decision["play"] = PlayToJson(s, world);
  decision["edges"] = EdgesToJson(generator, world, explain);
  decision["parameters"] = FormulaParametersToJson(generator.formulas());
}

}  // namespace pbs
