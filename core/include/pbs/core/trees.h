// The decision-tree engine (seed 7.8): loads a game or player tree from JSON, validates it
// strictly (conditions against the plugin host, weights against the base maps, skills against
// the loaded skill plugins), and walks it every tick for the game and for each robot. The format is
// described in docs/trees.md and trees/schema.json.
//
// Not for the tests themselves (those are `condition` plugins), nor for handing the skills out
// to robots (the tick's skill assignment does that with the leaves this returns).
//
// @code
//   pbs::TreeOptions options{&host, host.Names(pbs::sdk::PluginKind::kBaseMap)};
//   pbs::TreeSource player(config.player_tree, pbs::TreeKind::kPlayer, options);  // throws
//   std::vector<pbs::TreeMemory> memories(world.team.size());  // one per robot, kept by you
//   for (int i = 0; i < n; ++i) {
//     ctx.robot_index = i;
//     const pbs::TreeLeaf& state = player.tree()->Evaluate(ctx, memories[i]);
//     // state.name == "OurBall/InPath/MyBall/Pass", state.skill_id, state.map_weights ...
//   }
//   if (auto r = player.ReloadIfChanged(); !r.ok) log(r.error);  // the old tree stays
// @endcode
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "pbs/core/plugin_host.h"
#include "pbs/sdk/condition.h"

namespace pbs {

class PluginFaults;
class SkillRegistry;

/// A game tree's leaves are skill lists for the team; a player tree's are player states.
enum class TreeKind : std::uint8_t { kGame, kPlayer };

/// "game" or "player".
const char* ToString(TreeKind kind);

/// What a tree needs from the rest of the strategy when it is loaded.
struct TreeOptions {
  /// Finds and creates the condition plugins; must outlive the trees loaded with it.
  PluginHost* host = nullptr;
  /// The base maps a player leaf's weights may name (normally the host's base_map plugins).
  std::vector<std::string> base_maps;
  /// Parameter overrides of the strategy config by plugin name, applied before a node's own
  /// "params" (null: none).
  const std::map<std::string, std::vector<ParamOverride>>* plugin_params = nullptr;
  /// The skills leaves may name (by their declared names, pbs/core/skill_registry.h); null: every
  /// skill plugin of `host`.
  std::shared_ptr<const SkillRegistry> skills;
  /// Where condition faults go when the trees are evaluated (the strategy's; must outlive the
  /// trees). Null: a fault throws PluginError.
  PluginFaults* faults = nullptr;
};

/// One leaf: the end of exactly one path, so its path is stored with it.
struct TreeLeaf {
  std::string name;               ///< branch labels joined by '/': "OurBall/InPath/MyBall/Pass"
  std::string pointer;            ///< JSON pointer of the leaf object in its file
  std::vector<std::string> path;  ///< branch labels from the root: {"Ball", "Shoot", "!Goal"}
  std::vector<int> path_nodes;    ///< indices into Tree::nodes(), root first, this leaf last
  std::string description;
  // Game tree leaves:
  std::vector<std::string> skills;  ///< the team's skills, a multiset in file order
  std::vector<int> skill_ids;       ///< the same as wire ids
  // Player tree leaves:
  std::string skill;  ///< the player state's skill hint
  int skill_id = -1;
  std::vector<std::pair<std::string, double>> weights;  ///< base-map weights in file order
  /// Weight per TreeOptions::base_maps entry (same order; 0 for a map the leaf does not name).
  std::vector<double> map_weights;
};

/// One condition test inside a node (a node holds one, a "cases" node one per case).
struct TreeTest {
  std::string condition;  ///< the plugin's name
  std::string pointer;    ///< JSON pointer of the object naming the condition
  sdk::Params params;     ///< resolved: code, manifest, config, then the node's own
  std::shared_ptr<const sdk::Condition> plugin;
};

/// A node as the GUI draws it: plain data, children in branch order.
struct TreeNode {
  enum class Type : std::uint8_t { kTest, kCases, kLeaf };
  Type type = Type::kLeaf;
  std::string pointer;  ///< JSON pointer of the node ("" for the root)
  std::string label;    ///< label of the branch from the parent ("" for the root)
  int parent = -1;
  /// kTest: {true child, false child}; kCases: one child per case, then the "otherwise" child.
  std::vector<int> children;
  /// Indices into Tree::tests(): kTest one, kCases one per case (children[i] is taken when
  /// tests[i] is the first that holds; children.back() when none holds).
  std::vector<int> tests;
  int leaf = -1;  ///< index into Tree::leaves() for a leaf
};

/// What a tree remembers for one evaluator (the game, or one robot), owned by the caller.
/// Hysteresis and timers live here; plugins are stateless. A memory made for one tree adapts
/// itself to another (a reload): see Tree::Evaluate.
struct TreeMemory {
  std::uint64_t tree_serial = 0;          ///< which loaded tree it is laid out for (0: none)
  std::uint64_t evaluations = 0;          ///< how many times it was evaluated
  std::vector<sdk::NodeMemory> tests;     ///< one per Tree::tests() entry
  std::vector<std::uint64_t> visited_at;  ///< evaluation that last visited each test
  std::vector<std::string> keys;          ///< each test's identity, for reloads
  /// Forgets everything (the next evaluation starts fresh).
  void Reset() { *this = TreeMemory{}; }
};

class Tree {
 public:
  /// Loads and validates a tree file; throws pbs::Error "FILE: POINTER: what" on any problem.
  static std::shared_ptr<const Tree> Load(const std::string& path, TreeKind kind,
                                          const TreeOptions& options);
  /// The same from text; `file` names it in errors.
  static std::shared_ptr<const Tree> Parse(const std::string& text, const std::string& file,
                                           TreeKind kind, const TreeOptions& options);

  /// Walks the tree from the root: at each node the first test that holds picks its branch.
  /// Deterministic, and allocation-free once `memory` is laid out for this tree. A memory laid
  /// out for another tree (before a reload) is adapted first: a test keeps its memory when the
  /// new tree has a test at the same JSON pointer naming the same condition, otherwise starts
  /// fresh. A test not visited on the previous evaluation also starts fresh.
  /// A condition that throws is a fault (TreeOptions::faults) and does not hold: a test node
  /// takes its '!' branch, a cases node tries its next case (then "otherwise"); the test's
  /// memory stays as it was before the call.
  const TreeLeaf& Evaluate(const sdk::ConditionContext& ctx, TreeMemory& memory) const;

  TreeKind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  const std::string& description() const { return description_; }
  const std::vector<TreeNode>& nodes() const { return nodes_; }  ///< nodes()[0] is the root
  const std::vector<TreeTest>& tests() const { return tests_; }
  const std::vector<TreeLeaf>& leaves() const { return leaves_; }
  const std::vector<std::string>& base_maps() const { return base_maps_; }
  /// The leaf called `name`, or null.
  const TreeLeaf* FindLeaf(const std::string& name) const;
  std::uint64_t serial() const { return serial_; }

 private:
  friend class TreeBuilder;
  void Adopt(TreeMemory& memory) const;

  TreeKind kind_ = TreeKind::kGame;
  std::string file_;
  std::string description_;
  std::vector<TreeNode> nodes_;
  std::vector<TreeTest> tests_;
  std::vector<TreeLeaf> leaves_;
  std::vector<std::string> base_maps_;
  PluginFaults* faults_ = nullptr;
  std::uint64_t serial_ = 0;
};

/// The outcome of a reload.
struct TreeReload {
  bool ok = true;        ///< false: the file was refused and the old tree kept
  bool changed = false;  ///< a new tree was swapped in
  std::string error;     ///< the refusal, "FILE: POINTER: what"
};

/// A tree file that can be reloaded while the strategy runs. The current tree is handed out as
/// a shared pointer, so a tick that holds one finishes on it while a reload swaps in the next.
/// Safe to call from two threads (the GUI reloads, the tick evaluates).
class TreeSource {
 public:
  /// Loads `path`; throws pbs::Error when it is refused (there is no old tree to keep).
  /// `options.host` and `options.plugin_params` must outlive the source (reloads use them).
  TreeSource(std::string path, TreeKind kind, TreeOptions options);

  std::shared_ptr<const Tree> tree() const;
  /// Reads the file again. Valid: swapped in. Refused: the old tree stays, the error is returned.
  TreeReload Reload();
  /// Reload() when the file's modification time or size changed since the last attempt.
  TreeReload ReloadIfChanged();
  /// Parses `text` as this source's file (same kind and options; errors name path()) and swaps
  /// it in without touching the disk, for live tuning. The new tree has a new serial, so the
  /// strategy rebuilds what it derived from the old one. The file's stamp is left as it was:
  /// a later ReloadIfChanged() still picks up a change on disk (and then drops this text).
  /// Refused: throws pbs::Error with Tree::Parse's message and the old tree stays.
  void Replace(const std::string& text);
  const std::string& path() const { return path_; }
  /// The error of the last refused reload ("" after a successful one).
  std::string last_error() const;

 private:
  struct Stamp {
    std::int64_t time_ns = 0;  ///< modification time, in the file clock's ticks
    std::uintmax_t size = 0;
    friend bool operator==(const Stamp&, const Stamp&) = default;
  };
  Stamp StampOf() const;

  std::string path_;
  TreeKind kind_;
  TreeOptions options_;
  mutable std::mutex mutex_;
  std::shared_ptr<const Tree> tree_;
  std::string last_error_;
  Stamp stamp_;
};

}  // namespace pbs
