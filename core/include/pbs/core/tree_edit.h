// Live tuning of a player tree's base-map weights (the GUI's Heat Maps tab): a weight is edited
// in memory, swapped into the running strategy at once (TreeSource::Replace, so the next tick
// uses it), and written back to the tree's JSON file on request with everything else in the file
// kept as it was (descriptions, conditions, key order; formatted with a 2-space indent).
//
// Not for editing the tree's shape, conditions or skills (edit the file; the strategy reloads
// it), nor for the heat maps themselves (Strategy::MapOf draws them). Not thread-safe: one
// editor belongs to one thread (the GUI's); the source it feeds may be read by the tick thread.
//
// @code
//   pbs::TreeWeightEditor editor(strategy.player_tree());  // throws naming the file
//   editor.SetWeight("OurBall/InPath/MyBall/Goal", "forward_field", 0.4);  // the next tick uses it
//   if (editor.dirty()) editor.Save();  // temp file + rename
//   if (editor.ReloadIfChanged()) redraw();  // someone edited the file: their version wins
// @endcode
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pbs {

class TreeSource;

/// The base-map weights of a player tree's leaves, edited in memory for live tuning and
/// written back to the tree's JSON file with everything else in it kept (formatted, 2-space
/// indent).
class TreeWeightEditor {
 public:
  /// Reads `source`'s file (strict JSON, pbs::LoadJsonFile); throws pbs::Error naming the file.
  /// `source` must be a player tree and must outlive the editor.
  explicit TreeWeightEditor(TreeSource& source);
  ~TreeWeightEditor();
  TreeWeightEditor(const TreeWeightEditor&) = delete;
  TreeWeightEditor& operator=(const TreeWeightEditor&) = delete;

  /// The tree's file (the source's path).
  const std::string& path() const;
  /// The player states (leaf names) of the current tree, in file order.
  std::vector<std::string> States() const;
  /// The weights a state's leaf names in its file, in file order; throws pbs::Error
  /// "FILE: unknown player state 'X' (did you mean 'Y'?)".
  std::vector<std::pair<std::string, double>> Weights(const std::string& state) const;
  /// Every base map a leaf may name (the tree's base_maps()), for one trackbar each.
  const std::vector<std::string>& BaseMaps() const;
  /// Sets one weight of a state (adds the key at the end of the leaf's "weights" object when
  /// absent; creates "weights" when the leaf has none), then Replace()s the source's tree with
  /// the new text so the next strategy tick uses it. Throws pbs::Error for an unknown state or
  /// map (with did-you-mean) or a weight outside [0, 1] or not finite, leaving text and tree
  /// unchanged. A whole-number weight (0, 1) is written as an integer, as the shipped files do.
  void SetWeight(const std::string& state, const std::string& map, double weight);
  /// The file's JSON as it would be saved: dump(2) plus a trailing newline.
  std::string Text() const;
  /// Edits not saved yet.
  bool dirty() const { return dirty_; }
  /// Writes Text() to the file (a temp file next to it, then a rename, so a reader never sees
  /// half a file), clears dirty. Throws pbs::Error naming the file when it cannot be written.
  void Save();
  /// When the file on disk changed since it was read or saved (mtime or size): re-reads it,
  /// drops unsaved edits, and reloads the source's tree from disk (TreeSource::Reload). Returns
  /// true when it re-read. A file that no longer parses, or whose tree the source refuses:
  /// throws pbs::Error and keeps the old text (and tree); that version of the file is not
  /// retried until it changes again.
  bool ReloadIfChanged();

 private:
  struct Stamp {
    std::int64_t time_ns = 0;
    std::uintmax_t size = 0;
    friend bool operator==(const Stamp&, const Stamp&) = default;
  };
  Stamp StampOf() const;
  /// Throws the unknown-state error when `state` is not a leaf of the current tree.
  std::string LeafPointer(const std::string& state) const;

  TreeSource& source_;
  std::vector<std::string> base_maps_;
  struct Doc;  // the file's JSON (kept out of this header: nlohmann is heavy)
  std::unique_ptr<Doc> doc_;
  Stamp stamp_;
  bool dirty_ = false;
};

}  // namespace pbs
