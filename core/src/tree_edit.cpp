#include "pbs/core/tree_edit.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/text_file.h"
#include "pbs/core/trees.h"

namespace pbs {

struct TreeWeightEditor::Doc {
  Json json;
};

namespace {

const Json& Resolve(const Json& doc, const std::string& pointer, const std::string& file,
                    const std::string& state) {
  const Json::json_pointer p(pointer);
  if (!doc.contains(p) || !doc.at(p).is_object())
    throw Error(file + ": " + pointer + ": the leaf of player state '" + state +
                "' is not in the file as read (it changed on disk: reload it)");
  return doc.at(p);
}

}  // namespace

TreeWeightEditor::TreeWeightEditor(TreeSource& source)
    : source_(source), doc_(std::make_unique<Doc>()) {
  const auto tree = source_.tree();
  if (tree->kind() != TreeKind::kPlayer)
    throw Error(source_.path() + ": only a player tree's weights can be edited, this is a " +
                ToString(tree->kind()) + " tree");
  base_maps_ = tree->base_maps();
  stamp_ = StampOf();
  doc_->json = LoadJsonFile(source_.path());
}

TreeWeightEditor::~TreeWeightEditor() = default;

const std::string& TreeWeightEditor::path() const {
  return source_.path();
}

std::vector<std::string> TreeWeightEditor::States() const {
  std::vector<std::string> names;
  for (const auto& leaf : source_.tree()->leaves()) names.push_back(leaf.name);
  return names;
}

const std::vector<std::string>& TreeWeightEditor::BaseMaps() const {
  return base_maps_;
}

std::string TreeWeightEditor::LeafPointer(const std::string& state) const {
  const auto tree = source_.tree();
  if (const TreeLeaf* leaf = tree->FindLeaf(state)) return leaf->pointer;
  throw Error(path() + ": unknown player state '" + state + "'" + DidYouMean(state, States()));
}

std::vector<std::pair<std::string, double>> TreeWeightEditor::Weights(
    const std::string& state) const {
  const std::string pointer = LeafPointer(state);
  const Json& leaf = Resolve(doc_->json, pointer, path(), state);
  std::vector<std::pair<std::string, double>> out;
  const auto it = leaf.find("weights");
  if (it == leaf.end() || !it->is_object()) return out;
  for (const auto& [map, value] : it->items())
    out.emplace_back(
        map, ExpectNumber(value, path(), JoinPointer(JoinPointer(pointer, "weights"), map)));
  return out;
}

void TreeWeightEditor::SetWeight(const std::string& state, const std::string& map, double weight) {
  const std::string pointer = LeafPointer(state);
  if (std::find(base_maps_.begin(), base_maps_.end(), map) == base_maps_.end())
    throw Error(path() + ": unknown base map '" + map + "'" + DidYouMean(map, base_maps_));
  if (!std::isfinite(weight))
    throw Error(path() + ": weight of base map '" + map + "' in player state '" + state +
                "' is not a finite number");
  if (weight < 0 || weight > 1)
    throw Error(path() + ": weight " + FormatNumber(weight) + " of base map '" + map +
                "' in player state '" + state + "' is out of range [0, 1]");
  Resolve(doc_->json, pointer, path(), state);  // the leaf must be there as an object already
  Json edited = doc_->json;
  Json& weights = edited.at(Json::json_pointer(pointer))["weights"];  // null when absent
  if (!weights.is_null() && !weights.is_object())
    throw Error(path() + ": " + pointer + "/weights: expected an object, got " +
                JsonTypeName(weights));
  if (weight == std::floor(weight))
    weights[map] = static_cast<int>(weight);
  else
    weights[map] = weight;
  source_.Replace(edited.dump(2) + "\n");  // throws with the tree's message: nothing changed
  doc_->json = std::move(edited);
  dirty_ = true;
}

std::string TreeWeightEditor::Text() const {
  return doc_->json.dump(2) + "\n";
}

void TreeWeightEditor::Save() {
  try {
    WriteTextFileAtomically(path(), Text());
  } catch (const Error& e) {
    std::string why = e.what();  // "PATH: cannot write: REASON"
    if (why.starts_with(path() + ": ")) why.erase(0, path().size() + 2);
    throw Error(path() + ": cannot save: " + why);
  }
  stamp_ = StampOf();
  dirty_ = false;
}

bool TreeWeightEditor::ReloadIfChanged() {
  const Stamp stamp = StampOf();
  if (stamp == stamp_) return false;
  // This version of the file is dealt with whether or not it loads: a broken file throws once,
  // not on every poll.
  stamp_ = stamp;
  Json json = LoadJsonFile(path());
  const TreeReload r = source_.Reload();
  if (!r.ok) throw Error(r.error);
  doc_->json = std::move(json);
  dirty_ = false;
  return true;
}

TreeWeightEditor::Stamp TreeWeightEditor::StampOf() const {
  std::error_code ec;
  Stamp s;
  const auto time = std::filesystem::last_write_time(path(), ec);
  if (ec) return Stamp{};
  s.time_ns = static_cast<std::int64_t>(time.time_since_epoch().count());
  s.size = std::filesystem::file_size(path(), ec);
  return s;
}

}  // namespace pbs
