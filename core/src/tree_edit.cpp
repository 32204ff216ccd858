#include "pbs/core/tree_edit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/text_file.h"
#include "pbs/core/trees.h"

namespace pbs {

struct TreeWeightEditor::Doc {
  Json json;
};

namespace {

namespace fs = std::filesystem;

fs::path Canonical(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

bool IsUnder(const fs::path& file, const fs::path& dir) {
  const auto [d, f] = std::mismatch(dir.begin(), dir.end(), file.begin(), file.end());
  return d == dir.end() && f != file.end();
}

const Json& Resolve(const Json& doc, const std::string& pointer, const std::string& file,
                    const std::string& state) {
  const Json::json_pointer p(pointer);
  if (!doc.contains(p) || !doc.at(p).is_object())
    throw Error(file + ": " + pointer + ": the leaf of player state '" + state +
                "' is not in the file as read (it changed on disk: reload it)");
  return doc.at(p);
}

}  // namespace

std::string UserConfigFolder() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "pbs").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".config" / "pbs").string();
  throw Error("no folder for the user's files: neither XDG_CONFIG_HOME nor HOME is set");
}

bool IsShippedFile(const std::string& path) {
  const fs::path file = Canonical(path);
  const fs::path share = fs::path(ShareDir());
  if (IsUnder(file, Canonical(share))) return true;
  // A build tree's share/pbs/config and trees are links to the source tree's folders.
  for (const char* data : {"config", "trees"})
    if (IsUnder(file, Canonical(share / data))) return true;
  return false;
}

std::string DefaultTreeSavePath(const std::string& path) {
  if (!IsShippedFile(path)) return path;
  return (fs::path(UserConfigFolder()) / "trees" / fs::path(path).filename()).string();
}

TreeWeightEditor::TreeWeightEditor(TreeSource& source)
    : source_(source), doc_(std::make_unique<Doc>()) {
  const auto tree = source_.tree();
  if (tree->kind() != TreeKind::kPlayer)
    throw Error(source_.path() + ": only a player tree's weights can be edited, this is a " +
                ToString(tree->kind()) + " tree");
  base_maps_ = tree->base_maps();
  stamp_ = StampOf();
  doc_->json = LoadJsonFile(source_.path());
  try {
    save_path_ = DefaultTreeSavePath(source_.path());
  } catch (const Error&) {
    save_path_.clear();  // Save() says why; SaveAs() still works
  }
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

TreeSaveResult TreeWeightEditor::Save() {
  if (save_path_.empty())
    throw Error(path() + ": cannot save: it is a shipped file and " + [] {
      try {
        return UserConfigFolder();
      } catch (const Error& e) {
        return std::string(e.what());
      }
    }());
  return SaveAs(save_path_);
}

TreeSaveResult TreeWeightEditor::SaveAs(const std::string& target) {
  TreeSaveResult r;
  r.path = target;
  const bool own_file = Canonical(target) == Canonical(path());
  try {
    std::error_code ec;
    const fs::path folder = fs::path(target).parent_path();
    if (!folder.empty()) fs::create_directories(folder, ec);
    if (ec) throw Error(folder.string() + ": cannot create the folder: " + ec.message());
    if (fs::exists(target, ec)) {
      r.backup = target + ".bak";
      try {
        WriteTextFileAtomically(r.backup, ReadTextFile(target));
      } catch (const Error& e) {
        throw Error("cannot keep the old file as " + r.backup + ": " + e.what());
      }
    }
    WriteTextFileAtomically(target, Text());
  } catch (const Error& e) {
    std::string why = e.what();  // "TARGET: cannot write: REASON"
    if (why.starts_with(target + ": ")) why.erase(0, target.size() + 2);
    throw Error(target + ": cannot save: " + why);
  }
  if (!own_file) {
    // A config for --config naming the saved tree, relative to its own folder.
    const fs::path t(target);
    const fs::path config = t.parent_path() / (t.stem().string() + ".config.json");
    const std::string text = Json{{"trees", {{"player", t.filename().string()}}}}.dump(2) + "\n";
    std::error_code ec;
    try {
      if (!fs::exists(config, ec)) WriteTextFileAtomically(config.string(), text);
      if (ReadTextFile(config.string()) == text) r.config = config.string();
    } catch (const Error&) {
      // The tree is saved; without the config the user names it in their own (r.config "").
    }
  }
  save_path_ = target;
  if (own_file) stamp_ = StampOf();
  dirty_ = false;
  return r;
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
