// Live tuning of a player tree's base-map weights (the GUI's Heat Maps tab): a weight is edited
// in memory, swapped into the running strategy at once (TreeSource::Replace, so the next tick
// uses it), and saved on request with everything else in the file kept as it was (descriptions,
// conditions, key order; formatted with a 2-space indent). Save never writes the shipped trees
// (ShareDir(), the source tree's trees/ in a build tree): a tree read from there is saved to the
// user's own folder, UserConfigFolder()/trees/NAME, beside a config that names it
// (STEM.config.json beside it, `{"trees": {"player": "NAME"}}`) for `--config`. A tree read
// from the user's own file is saved back to it. The file a save replaces is kept as FILE.bak.
//
// Not for editing the tree's shape, conditions or skills (edit the file; the strategy reloads
// it), nor for the heat maps themselves (Strategy::MapOf draws them). Not thread-safe: one
// editor belongs to one thread (the GUI's); the source it feeds may be read by the tick thread.
//
// @code
//   pbs::TreeWeightEditor editor(strategy.player_tree());  // throws naming the file
//   editor.SetWeight("OurBall/InPath/MyBall/Goal", "forward_field", 0.4);  // the next tick uses it
//   if (editor.dirty()) editor.Save();  // to editor.save_path(); temp file + rename, FILE.bak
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

/// The folder of the user's own PBS files: $XDG_CONFIG_HOME/pbs when that is set to an absolute
/// path, else $HOME/.config/pbs. Throws pbs::Error when neither variable is usable.
std::string UserConfigFolder();
/// True when `path` lies in the shipped data: ShareDir() (installed share/pbs/, or a build tree's
/// share/pbs/ whose config/ and trees/ link to the source tree's), symbolic links resolved.
bool IsShippedFile(const std::string& path);
/// Where Save writes a tree read from `path`: `path` itself when it is the user's own (not
/// IsShippedFile), else UserConfigFolder()/trees/<file name of path>.
std::string DefaultTreeSavePath(const std::string& path);

/// What a save wrote.
struct TreeSaveResult {
  std::string path;    ///< the tree file written
  std::string backup;  ///< PATH.bak holding the file it replaced; "" when there was none
  /// A config naming the saved tree as trees.player (for --config, layered over the shipped
  /// config): PATH's folder/STEM.config.json, written when absent. "" when the tree was saved
  /// back to the file the strategy reads, or when a different file already has that name.
  std::string config;
};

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

  /// The tree's file (the source's path): what the strategy reads and the editor watches.
  const std::string& path() const;
  /// Where Save() writes: DefaultTreeSavePath(path()) at first, the last SaveAs() target after;
  /// "" when there is no user folder (Save() then throws saying why).
  const std::string& save_path() const { return save_path_; }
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
  /// SaveAs(save_path()).
  TreeSaveResult Save();
  /// Writes Text() to `target` (folders created; a temp file next to it, then a rename, so a
  /// reader never sees half a file), after copying the file it replaces to TARGET.bak the same
  /// way; writes the config of TreeSaveResult::config when `target` is not path(); clears dirty;
  /// save_path() becomes `target`. The strategy keeps running the edited tree; it reads `target`
  /// only when a config names it. Throws pbs::Error "TARGET: cannot save: REASON" (dirty kept).
  TreeSaveResult SaveAs(const std::string& target);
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
  std::string save_path_;
  std::vector<std::string> base_maps_;
  struct Doc;  // the file's JSON (kept out of this header: nlohmann is heavy)
  std::unique_ptr<Doc> doc_;
  Stamp stamp_;
  bool dirty_ = false;
};

}  // namespace pbs
