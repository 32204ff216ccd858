#include "pbs/core/trees.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <set>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/plugin_faults.h"
#include "pbs/core/skill_registry.h"

namespace pbs {
namespace {

std::atomic<std::uint64_t> next_serial{1};

constexpr std::size_t kMaxTreeDepth = 64;

const std::vector<std::string> kNodeKeys = {"condition", "params", "description", "cases",
                                            "otherwise", "skills", "skill",       "weights"};

std::string Join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string Quoted(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const auto& s : items) q.push_back("'" + s + "'");
  return Join(q, ", ");
}

/// A near miss, or a candidate whose stem (before the first '_') is one: base maps are named
/// "opponents_circle", "opponents_cone", and a person often types only the stem.
std::string SuggestName(const std::string& word, const std::vector<std::string>& candidates) {
  std::string near = NearMiss(word, candidates);
  if (!near.empty()) return near;
  std::vector<std::string> stems;
  for (const auto& c : candidates) stems.push_back(c.substr(0, c.find('_')));
  near = NearMiss(word, stems);
  if (near.empty()) return near;
  for (const auto& c : candidates)
    if (c.substr(0, c.find('_')) == near) return c;
  return std::string();
}

std::string Suggest(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string near = SuggestName(word, candidates);
  return near.empty() ? std::string() : " (did you mean '" + near + "'?)";
}

}  // namespace

const char* ToString(TreeKind kind) {
  return kind == TreeKind::kGame ? "game" : "player";
}

/// Builds a Tree from JSON, validating as it goes (the first problem throws).
class TreeBuilder {
 public:
  TreeBuilder(Tree& tree, const TreeOptions& options) : t_(tree), options_(options) {}

  void Build(const Json& doc) {
    if (!options_.host) throw Error(t_.file_ + ": no plugin host to find conditions in");
    if (!doc.is_object())
      JsonFail(t_.file_, "", "expected a tree (an object), got " + JsonTypeName(doc));
    std::vector<std::string> path;
    std::vector<int> nodes;
    ParseNode(doc, "", "", -1, path, nodes, true);
  }

 private:
  int NewNode(TreeNode::Type type, const std::string& pointer, const std::string& label,
              int parent) {
    TreeNode n;
    n.type = type;
    n.pointer = pointer;
    n.label = label;
    n.parent = parent;
    t_.nodes_.push_back(std::move(n));
    return static_cast<int>(t_.nodes_.size()) - 1;
  }

  /// The node key `k` is a misspelling of, or "". Labels are CamelCase by convention, so only
  /// a lower-case key sharing its first letter with a node key counts as a typo.
  static std::string Typo(const std::string& k) {
    if (k.empty() || !std::islower(static_cast<unsigned char>(k[0]))) return std::string();
    const std::string near = NearMiss(k, kNodeKeys);
    return !near.empty() && near[0] == k[0] ? near : std::string();
  }

  /// Refuses keys that look like misspelt node keys before they are taken for branch labels.
  void CheckTypos(const JsonObject& o, const std::vector<std::string>& keys,
                  const std::vector<std::string>& allowed) {
    for (const auto& k : keys) {
      const std::string near = Typo(k);
      if (!near.empty())
        o.Fail(k, "unknown key '" + k + "' (did you mean '" + near +
                      "'?); expected one of: " + Join(allowed, ", ") + " and the branch labels");
    }
  }

  void CheckLabel(const JsonObject& o, const std::string& label) {
    if (label.empty() || label.find('/') != std::string::npos)
      o.Fail(label,
             "a branch label must be non-empty and must not contain '/' (got '" + label + "')");
  }

  int AddTest(const JsonObject& o) {
    TreeTest test;
    test.pointer = o.pointer();
    test.condition = o.String("condition");
    options_.host->Require(test.condition, sdk::PluginKind::kCondition, t_.file_,
                           o.PointerTo("condition"));
    std::vector<ParamOverride> overrides;
    if (options_.plugin_params) {
      auto it = options_.plugin_params->find(test.condition);
      if (it != options_.plugin_params->end()) overrides = it->second;
    }
    if (o.Has("params")) {
      JsonObject po = o.Object("params");
      for (const auto& key : po.Keys()) {
        const Json& v = po.Get(key);
        ParamOverride ov;
        ov.name = key;
        ov.file = t_.file_;
        ov.pointer = po.PointerTo(key);
        if (v.is_boolean()) {
          ov.value = v.get<bool>() ? 1 : 0;
          ov.is_boolean = true;
        } else {
          ov.value = ExpectNumber(v, t_.file_, ov.pointer);
          ov.is_integer = v.is_number_integer();
        }
        overrides.push_back(std::move(ov));
      }
    }
    test.params = options_.host->ResolveParams(test.condition, overrides);
    auto it = plugins_.find(test.condition);
    if (it == plugins_.end())
      it = plugins_.emplace(test.condition, options_.host->Create<sdk::Condition>(test.condition))
               .first;
    test.plugin = it->second;
    if (o.Has("description")) o.String("description");
    t_.tests_.push_back(std::move(test));
    return static_cast<int>(t_.tests_.size()) - 1;
  }

  int ParseNode(const Json& v, const std::string& pointer, const std::string& label, int parent,
                std::vector<std::string>& path, std::vector<int>& nodes, bool root = false) {
    if (!v.is_object())
      JsonFail(t_.file_, pointer, "expected a node (an object), got " + JsonTypeName(v));
    // The parser recurses once per level and every leaf keeps its path: bound both.
    if (path.size() > kMaxTreeDepth)
      JsonFail(t_.file_, pointer,
               "the tree is deeper than " + std::to_string(kMaxTreeDepth) +
                   " levels (the seed's trees have 5; a deeper one is not a decision tree)");
    JsonObject o(v, t_.file_, pointer);
    if (root) {
      if (o.Has("$schema")) o.String("$schema");
      if (o.Has("description")) t_.description_ = o.String("description");
    }
    const bool leaf = v.contains("skills") || v.contains("skill") || v.contains("weights");
    if (leaf) return ParseLeaf(o, pointer, label, parent, path, nodes);
    if (v.contains("cases")) return ParseCases(o, pointer, label, parent, path, nodes);
    if (v.contains("condition")) return ParseTest(o, pointer, label, parent, path, nodes);
    std::vector<std::string> found;
    for (const auto& k : o.Keys()) {
      const std::string near = Typo(k);
      found.push_back("'" + k + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    JsonFail(t_.file_, pointer,
             std::string("expected a node: an object with \"condition\" (a test), \"cases\" (the "
                         "first case that holds) or, for a leaf, ") +
                 (t_.kind_ == TreeKind::kGame ? "\"skills\"" : "\"skill\" and \"weights\"") +
                 (found.empty() ? "" : "; found " + Join(found, ", ")));
  }

  /// A test node: "condition", optional "params"/"description", branches 'L' and '!L'.
  int ParseTest(const JsonObject& o, const std::string& pointer, const std::string& label,
                int parent, std::vector<std::string>& path, std::vector<int>& nodes) {
    const int index = NewNode(TreeNode::Type::kTest, pointer, label, parent);
    const int test = AddTest(o);
    t_.nodes_[static_cast<std::size_t>(index)].tests.push_back(test);
    const std::string condition = t_.tests_[static_cast<std::size_t>(test)].condition;

    std::vector<std::string> rest;
    for (const auto& k : o.Keys())
      if (k != "condition" && k != "params" && k != "description" &&
          !(pointer.empty() && k == "$schema"))
        rest.push_back(k);
    std::vector<std::string> positives, unpaired;
    for (const auto& k : rest)
      if (!k.empty() && k[0] != '!' && std::find(rest.begin(), rest.end(), "!" + k) != rest.end())
        positives.push_back(k);
    for (const auto& k : rest)
      if (std::find(positives.begin(), positives.end(), k) == positives.end() &&
          (k.empty() || k[0] != '!' ||
           std::find(positives.begin(), positives.end(), k.substr(1)) == positives.end()))
        unpaired.push_back(k);
    CheckTypos(o, unpaired, {"condition", "params", "description"});
    const std::string where = "condition '" + condition + "'";
    if (positives.empty()) {
      std::vector<std::string> neg, pos;
      for (const auto& k : rest) (k.empty() || k[0] != '!' ? pos : neg).push_back(k);
      if (!pos.empty())
        JsonFail(t_.file_, pointer,
                 where + " has no branch for its false outcome (expected a key '!" + pos[0] +
                     "' next to '" + pos[0] + "'" + (neg.empty() ? "" : "; found " + Quoted(neg)) +
                     ")");
      if (!neg.empty())
        JsonFail(t_.file_, pointer,
                 where + " has no branch for its true outcome (expected a key '" +
                     neg[0].substr(1) + "' next to '" + neg[0] + "')");
      JsonFail(t_.file_, pointer,
               where +
                   " has no branches (expected a label 'X' for the true outcome and '!X' "
                   "for the false one)");
    }
    if (positives.size() > 1)
      JsonFail(t_.file_, pointer,
               where + " has more than two branches (" + Quoted(rest) +
                   "): a test node has one label 'X' and its negation '!X'");
    const std::string l = positives[0];
    for (const auto& k : rest)
      if (k != l && k != "!" + l)
        o.Fail(k, "unknown key '" + k +
                      "': a test node has \"condition\", \"params\", "
                      "\"description\" and the branches '" +
                      l + "' and '!" + l + "'");
    CheckLabel(o, l);
    o.Allow(l);
    o.Allow("!" + l);
    o.Finish();

    nodes.push_back(index);
    const int yes = Child(o, l, index, path, nodes);
    const int no = Child(o, "!" + l, index, path, nodes);
    nodes.pop_back();
    t_.nodes_[static_cast<std::size_t>(index)].children = {yes, no};
    return index;
  }

  int Child(const JsonObject& o, const std::string& label, int parent,
            std::vector<std::string>& path, std::vector<int>& nodes) {
    path.push_back(label);
    const int child = ParseNode(o.json()[label], o.PointerTo(label), label, parent, path, nodes);
    path.pop_back();
    return child;
  }

  /// The one branch key of a case or of "otherwise".
  std::string SingleLabel(const JsonObject& o, const std::vector<std::string>& reserved,
                          const std::string& what) {
    std::vector<std::string> labels;
    for (const auto& k : o.Keys())
      if (std::find(reserved.begin(), reserved.end(), k) == reserved.end()) labels.push_back(k);
    CheckTypos(o, labels, reserved);
    if (labels.empty())
      JsonFail(t_.file_, o.pointer(),
               what + " has no branch (expected one label key holding its node)");
    if (labels.size() > 1)
      JsonFail(t_.file_, o.pointer(),
               what + " has more than one branch (" + Quoted(labels) +
                   "): it holds one label and its node");
    CheckLabel(o, labels[0]);
    o.Allow(labels[0]);
    return labels[0];
  }

  /// A cases node: "cases" [{condition, params?, description?, LABEL: node}, ...] and
  /// "otherwise" {LABEL: node}.
  int ParseCases(const JsonObject& o, const std::string& pointer, const std::string& label,
                 int parent, std::vector<std::string>& path, std::vector<int>& nodes) {
    const int index = NewNode(TreeNode::Type::kCases, pointer, label, parent);
    const Json& cases = o.Get("cases");
    const std::string cases_ptr = o.PointerTo("cases");
    if (!cases.is_array() || cases.empty())
      JsonFail(t_.file_, cases_ptr,
               "expected a non-empty array of cases, got " +
                   (cases.is_array() ? std::string("an empty array") : JsonTypeName(cases)));
    if (o.Has("description")) o.String("description");
    if (!o.Has("otherwise"))
      JsonFail(t_.file_, pointer,
               "a \"cases\" node has no branch for when no case holds (expected a key "
               "\"otherwise\" holding one label and its node)");
    if (pointer.empty() && o.Has("$schema")) o.String("$schema");
    o.Allow("otherwise");
    o.Finish();

    nodes.push_back(index);
    std::vector<int> children;
    std::set<std::string> labels;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string case_ptr = JoinPointer(cases_ptr, i);
      if (!cases[i].is_object())
        JsonFail(t_.file_, case_ptr, "expected a case (an object), got " + JsonTypeName(cases[i]));
      JsonObject co(cases[i], t_.file_, case_ptr);
      if (!cases[i].contains("condition"))
        JsonFail(t_.file_, case_ptr,
                 "a case needs a \"condition\" (the test that selects its branch)");
      const int test = AddTest(co);
      t_.nodes_[static_cast<std::size_t>(index)].tests.push_back(test);
      const std::string l = SingleLabel(co, {"condition", "params", "description"}, "case");
      co.Finish();
      if (!labels.insert(l).second) co.Fail(l, "label '" + l + "' is used twice in this node");
      children.push_back(Child(co, l, index, path, nodes));
    }
    JsonObject oo = o.Object("otherwise");
    const std::string l = SingleLabel(oo, {}, "\"otherwise\"");
    oo.Finish();
    if (!labels.insert(l).second) oo.Fail(l, "label '" + l + "' is used twice in this node");
    children.push_back(Child(oo, l, index, path, nodes));
    nodes.pop_back();
    t_.nodes_[static_cast<std::size_t>(index)].children = std::move(children);
    return index;
  }

  int ParseLeaf(const JsonObject& o, const std::string& pointer, const std::string& label,
                int parent, std::vector<std::string>& path, std::vector<int>& nodes) {
    const int index = NewNode(TreeNode::Type::kLeaf, pointer, label, parent);
    TreeLeaf leaf;
    leaf.pointer = pointer;
    leaf.path = path;
    leaf.path_nodes = nodes;
    leaf.path_nodes.push_back(index);
    leaf.name = Join(path, "/");
    if (path.empty()) JsonFail(t_.file_, pointer, "the root of a tree must be a test, not a leaf");
    if (o.Has("description")) leaf.description = o.String("description");
    if (t_.kind_ == TreeKind::kGame) {
      const Json& skills = o.Get("skills");
      const std::string sp = o.PointerTo("skills");
      if (!skills.is_array() || skills.empty())
        JsonFail(t_.file_, sp,
                 "expected a non-empty array of skill names, got " +
                     (skills.is_array() ? std::string("an empty array") : JsonTypeName(skills)));
      for (std::size_t i = 0; i < skills.size(); ++i) {
        const std::string p = JoinPointer(sp, i);
        if (!skills[i].is_string())
          JsonFail(t_.file_, p, "expected a skill name, got " + JsonTypeName(skills[i]));
        const std::string s = skills[i].get<std::string>();
        leaf.skills.push_back(s);
        leaf.skill_ids.push_back(SkillId(s, p));
      }
    } else {
      leaf.skill = o.String("skill");
      leaf.skill_id = SkillId(leaf.skill, o.PointerTo("skill"));
      JsonObject w = o.Object("weights");
      leaf.map_weights.assign(options_.base_maps.size(), 0.0);
      for (const auto& key : w.Keys()) {
        const auto it = std::find(options_.base_maps.begin(), options_.base_maps.end(), key);
        if (it == options_.base_maps.end())
          w.Fail(key, "no base map '" + key + "'" + Suggest(key, options_.base_maps));
        const double value = ExpectNumber(w.Get(key), t_.file_, w.PointerTo(key));
        if (value < 0 || value > 1)
          w.Fail(key, "weight " + FormatNumber(value) + " of base map '" + key +
                          "' is out of range [0, 1]");
        leaf.weights.emplace_back(key, value);
        leaf.map_weights[static_cast<std::size_t>(it - options_.base_maps.begin())] = value;
      }
      w.Finish();
    }
    o.Finish();
    t_.nodes_[static_cast<std::size_t>(index)].leaf = static_cast<int>(t_.leaves_.size());
    t_.leaves_.push_back(std::move(leaf));
    return index;
  }

  /// The wire id of the loaded skill the trees call `name`; otherwise fails naming the loaded
  /// ones, with a near miss.
  int SkillId(const std::string& name, const std::string& pointer) {
    if (!skills_) skills_ = options_.skills ? options_.skills : SkillRegistry::Load(*options_.host);
    if (const LoadedSkill* s = skills_->ByName(name)) return s->decl.id;
    const std::vector<std::string> names = skills_->Names();
    JsonFail(
        t_.file_, pointer,
        "no skill '" + name + "'" + DidYouMean(name, names) + "; skills are " +
            (names.empty() ? std::string("none (no skill plugin loaded)") : Join(names, ", ")));
  }

  Tree& t_;
  const TreeOptions& options_;
  std::map<std::string, std::shared_ptr<const sdk::Condition>> plugins_;
  std::shared_ptr<const SkillRegistry> skills_;
};

std::shared_ptr<const Tree> Tree::Load(const std::string& path, TreeKind kind,
                                       const TreeOptions& options) {
  return Parse(ReadTextFile(path), path, kind, options);
}

std::shared_ptr<const Tree> Tree::Parse(const std::string& text, const std::string& file,
                                        TreeKind kind, const TreeOptions& options) {
  const Json doc = ParseJson(text, file);
  auto tree = std::make_shared<Tree>();
  tree->kind_ = kind;
  tree->file_ = file;
  tree->base_maps_ = options.base_maps;
  tree->faults_ = options.faults;
  TreeBuilder(*tree, options).Build(doc);
  tree->serial_ = next_serial.fetch_add(1);
  return tree;
}

const TreeLeaf* Tree::FindLeaf(const std::string& name) const {
  for (const auto& l : leaves_)
    if (l.name == name) return &l;
  return nullptr;
}

void Tree::Adopt(TreeMemory& memory) const {
  TreeMemory fresh;
  fresh.tree_serial = serial_;
  fresh.evaluations = memory.evaluations;
  fresh.tests.resize(tests_.size());
  fresh.visited_at.assign(tests_.size(), 0);
  fresh.keys.reserve(tests_.size());
  for (const auto& t : tests_) fresh.keys.push_back(t.pointer + "#" + t.condition);
  for (std::size_t i = 0; i < tests_.size(); ++i) {
    for (std::size_t j = 0; j < memory.keys.size() && j < memory.tests.size(); ++j) {
      if (memory.keys[j] != fresh.keys[i]) continue;
      fresh.tests[i] = memory.tests[j];
      fresh.visited_at[i] = j < memory.visited_at.size() ? memory.visited_at[j] : 0;
      break;
    }
  }
  memory = std::move(fresh);
}

const TreeLeaf& Tree::Evaluate(const sdk::ConditionContext& ctx, TreeMemory& memory) const {
  if (nodes_.empty()) throw Error("evaluating an empty decision tree (load one with Tree::Load)");
  if (memory.tree_serial != serial_) Adopt(memory);
  const std::uint64_t now = ++memory.evaluations;
  const TreeNode* node = &nodes_[0];
  while (node->type != TreeNode::Type::kLeaf) {
    std::size_t branch = node->tests.size();  // "otherwise" / the false branch
    for (std::size_t i = 0; i < node->tests.size(); ++i) {
      const auto t = static_cast<std::size_t>(node->tests[i]);
      sdk::NodeMemory& m = memory.tests[t];
      if (memory.visited_at[t] + 1 != now) m = sdk::NodeMemory{};
      memory.visited_at[t] = now;
      const TreeTest& test = tests_[t];
      const sdk::NodeMemory before = m;
      bool holds = false;
      if (!Contain(faults_, test.condition, "Evaluate",
                   [&] { holds = test.plugin->Evaluate(ctx, test.params, m); })) {
        m = before;
        continue;
      }
      if (holds) {
        branch = i;
        break;
      }
    }
    node = &nodes_[static_cast<std::size_t>(node->children[branch])];
  }
  return leaves_[static_cast<std::size_t>(node->leaf)];
}

TreeSource::TreeSource(std::string path, TreeKind kind, TreeOptions options)
    : path_(std::move(path)), kind_(kind), options_(std::move(options)) {
  stamp_ = StampOf();
  tree_ = Tree::Load(path_, kind_, options_);
}

std::shared_ptr<const Tree> TreeSource::tree() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tree_;
}

std::string TreeSource::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

TreeSource::Stamp TreeSource::StampOf() const {
  std::error_code ec;
  Stamp s;
  const auto time = std::filesystem::last_write_time(path_, ec);
  if (ec) return Stamp{};
  s.time_ns = static_cast<std::int64_t>(time.time_since_epoch().count());
  s.size = std::filesystem::file_size(path_, ec);
  return s;
}

TreeReload TreeSource::Reload() {
  TreeReload result;
  const Stamp stamp = StampOf();
  try {
    auto tree = Tree::Load(path_, kind_, options_);
    std::lock_guard<std::mutex> lock(mutex_);
    tree_ = std::move(tree);
    last_error_.clear();
    stamp_ = stamp;
    result.changed = true;
  } catch (const Error& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_error_ = e.what();
    stamp_ = stamp;
    result.ok = false;
    result.error = e.what();
  }
  return result;
}

void TreeSource::Replace(const std::string& text) {
  auto tree = Tree::Parse(text, path_, kind_, options_);  // throws before anything changes
  std::lock_guard<std::mutex> lock(mutex_);
  tree_ = std::move(tree);
}

TreeReload TreeSource::ReloadIfChanged() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (StampOf() == stamp_) return TreeReload{};
  }
  return Reload();
}

}  // namespace pbs
