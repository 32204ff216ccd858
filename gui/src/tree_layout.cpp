#include "pbs/gui/tree_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "pbs/core/error.h"
#include "pbs/core/trees.h"

namespace pbs::gui {
namespace {

// The layout runs on two abstract axes: breadth (across a layer, where siblings sit side by
// side) and depth (from the root to the leaves). Top-down, breadth is x; left-right it is y.
struct Extents {
  double box_b = 0, box_d = 0, label_b = 0, label_d = 0;
  double band() const { return std::max(box_b, label_b); }
};

constexpr double kLabelPad = 3;  // between a branch label and the box it leads to

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string ValueText(const sdk::ParamDecl& decl, double v) {
  if (decl.type == sdk::ParamType::kBoolean) return v != 0 ? "true" : "false";
  return Number(v);
}

// "name=value" for each parameter whose value is not the plugin's own default.
std::vector<std::string> ChangedParams(const sdk::Params& params) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const sdk::ParamDecl& d = params.decls()[i];
    if (params.values()[i] != d.default_value)
      out.push_back(d.name + "=" + ValueText(d, params.values()[i]));
  }
  return out;
}

// The changed parameters when they fit a box line, else a count (the tooltip has them all).
std::string ShortParams(const sdk::Params& params) {
  constexpr std::size_t kShort = 28;
  const std::vector<std::string> changed = ChangedParams(params);
  std::string joined;
  for (const std::string& p : changed) joined += (joined.empty() ? "" : " ") + p;
  if (joined.size() <= kShort) return joined;
  return std::to_string(changed.size()) + " parameters set";
}

std::string ParamsTooltip(const TreeTest& test) {
  std::string text = test.condition + " (" + (test.pointer.empty() ? "/" : test.pointer) + ")";
  for (std::size_t i = 0; i < test.params.size(); ++i) {
    const sdk::ParamDecl& d = test.params.decls()[i];
    text += "\n  " + d.name + " = " + ValueText(d, test.params.values()[i]);
    if (!d.unit.empty() && d.unit != "1" && d.type == sdk::ParamType::kNumber) text += " " + d.unit;
    if (test.params.values()[i] != d.default_value)
      text += "  (default " + ValueText(d, d.default_value) + ")";
  }
  return text;
}

}  // namespace

TreeLayout LayOutTree(const std::vector<LayoutNodeInput>& nodes, const LayoutOptions& options) {
  TreeLayout out;
  if (nodes.empty()) return out;
  const int n = static_cast<int>(nodes.size());
  const bool top_down = options.orientation == TreeOrientation::kTopDown;

  std::vector<Extents> ext(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const LayoutNodeInput& in = nodes[i];
    ext[i] = top_down ? Extents{in.box_width, in.box_height, in.label_width, in.label_height}
                      : Extents{in.box_height, in.box_width, in.label_height, in.label_width};
  }

  // Depth of every node, checking that the children form a tree below the root.
  std::vector<int> depth(nodes.size(), -1);
  std::vector<int> order;  // breadth-first from the root
  depth[0] = 0;
  order.push_back(0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int p = order[k];
    for (const int c : nodes[static_cast<std::size_t>(p)].children) {
      if (c < 0 || c >= n)
        throw Error("tree layout: node " + std::to_string(p) + ": child " + std::to_string(c) +
                    " is not a node (there are " + std::to_string(n) + ")");
      if (depth[static_cast<std::size_t>(c)] >= 0)
        throw Error("tree layout: node " + std::to_string(c) +
                    ": reached twice (the nodes do not form a tree)");
      depth[static_cast<std::size_t>(c)] = depth[static_cast<std::size_t>(p)] + 1;
      order.push_back(c);
    }
  }
  for (int i = 0; i < n; ++i)
    if (depth[static_cast<std::size_t>(i)] < 0)
      throw Error("tree layout: node " + std::to_string(i) + ": not reachable from the root");

  // Each layer is as deep as its deepest label and box.
  const int layers = 1 + *std::max_element(depth.begin(), depth.end());
  std::vector<double> label_zone(static_cast<std::size_t>(layers), 0);
  std::vector<double> box_zone(static_cast<std::size_t>(layers), 0);
  for (int i = 0; i < n; ++i) {
    const auto l = static_cast<std::size_t>(depth[static_cast<std::size_t>(i)]);
    const Extents& e = ext[static_cast<std::size_t>(i)];
    label_zone[l] = std::max(label_zone[l], e.label_d > 0 ? e.label_d + kLabelPad : 0.0);
    box_zone[l] = std::max(box_zone[l], e.box_d);
  }
  std::vector<double> layer_start(static_cast<std::size_t>(layers), 0);
  double d = options.margin;
  for (std::size_t l = 0; l < layer_start.size(); ++l) {
    layer_start[l] = d;
    d += label_zone[l] + box_zone[l] + options.layer_gap;
  }
  const double total_depth = d - options.layer_gap + options.margin;

  // Band of each subtree: its widest layer (bottom-up over the breadth-first order).
  std::vector<double> band(nodes.size(), 0);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const auto i = static_cast<std::size_t>(*it);
    double children = 0;
    for (const int c : nodes[i].children) children += band[static_cast<std::size_t>(c)];
    if (!nodes[i].children.empty())
      children += options.sibling_gap * static_cast<double>(nodes[i].children.size() - 1);
    band[i] = std::max(ext[i].band(), children);
  }

  // Centres along the breadth axis, top-down through the bands.
  std::vector<double> centre(nodes.size(), 0);
  std::function<void(int, double)> place = [&](int node, double start) {
    const auto i = static_cast<std::size_t>(node);
    const std::vector<int>& kids = nodes[i].children;
    if (kids.empty()) {
      centre[i] = start + band[i] / 2;
      return;
    }
    double block = options.sibling_gap * static_cast<double>(kids.size() - 1);
    for (const int c : kids) block += band[static_cast<std::size_t>(c)];
    double b = start + (band[i] - block) / 2;
    for (const int c : kids) {
      place(c, b);
      b += band[static_cast<std::size_t>(c)] + options.sibling_gap;
    }
    const double mid = (centre[static_cast<std::size_t>(kids.front())] +
                        centre[static_cast<std::size_t>(kids.back())]) /
                       2;
    const double half = ext[i].band() / 2;
    centre[i] = std::clamp(mid, start + half, start + band[i] - half);
  };
  place(0, options.margin);
  const double total_breadth = band[0] + 2 * options.margin;

  // Back to x and y.
  auto rect = [&](double b0, double d0, double bs, double ds) {
    return top_down ? LayoutRect{b0, d0, bs, ds} : LayoutRect{d0, b0, ds, bs};
  };
  auto point = [&](double b, double dd) {
    return top_down ? LayoutPoint{b, dd} : LayoutPoint{dd, b};
  };
  out.nodes.resize(nodes.size());
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const auto l = static_cast<std::size_t>(depth[u]);
    const Extents& e = ext[u];
    LayoutNode& node = out.nodes[u];
    node.depth = depth[u];
    const double box_start = layer_start[l] + label_zone[l];
    node.box = rect(centre[u] - e.box_b / 2, box_start, e.box_b, e.box_d);
    const double label_start =
        e.label_d > 0 ? layer_start[l] + (label_zone[l] - kLabelPad - e.label_d) / 2 : box_start;
    node.label = rect(centre[u] - e.label_b / 2, label_start, e.label_b, e.label_d);
    node.edge_bend = point(centre[u], layer_start[l]);
    node.edge_to = point(centre[u], box_start);
  }
  for (int i = 0; i < n; ++i)
    for (const int c : nodes[static_cast<std::size_t>(i)].children) {
      const LayoutRect& p = out.nodes[static_cast<std::size_t>(i)].box;
      out.nodes[static_cast<std::size_t>(c)].edge_from =
          top_down ? LayoutPoint{p.x + p.width / 2, p.bottom()}
                   : LayoutPoint{p.right(), p.y + p.height / 2};
    }
  out.nodes[0].edge_from = out.nodes[0].edge_bend = out.nodes[0].edge_to;
  out.width = top_down ? total_breadth : total_depth;
  out.height = top_down ? total_depth : total_breadth;
  return out;
}

std::string CompactSkills(const std::vector<std::string>& skills) {
  std::string out;
  for (std::size_t i = 0; i < skills.size();) {
    std::size_t j = i;
    while (j < skills.size() && skills[j] == skills[i]) ++j;
    if (!out.empty()) out += ' ';
    out += skills[i];
    if (j - i > 1) out += "\u00d7" + std::to_string(j - i);
    i = j;
  }
  return out;
}

std::vector<std::string> WrapWords(const std::string& text, std::size_t max_chars) {
  auto length = [](const std::string& s) {
    std::size_t n = 0;
    for (const char ch : s) n += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
    return n;
  };
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && length(line) + 1 + length(word) > max_chars) {
      lines.push_back(line);
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
    word.clear();
  };
  for (const char ch : text) {
    if (ch == ' ')
      flush_word();
    else
      word += ch;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

double StackedSplit(double width, double height, double first_w, double first_h, double second_w,
                    double second_h, double max_scale) {
  if (first_w <= 0 || first_h <= 0 || second_w <= 0 || second_h <= 0 || height <= 0)
    return height / 2;
  const double cap1 = std::min(max_scale, width / first_w);
  const double cap2 = std::min(max_scale, width / second_w);
  const double even = height / (first_h + second_h);  // both limited by their height
  if (even <= std::min(cap1, cap2)) return first_h * even;
  // One (or both) is limited by the width: each gets what it can use, the spare is shared.
  const double need1 = first_h * cap1, need2 = second_h * cap2;
  if (need1 + need2 <= height) return need1 + (height - need1 - need2) / 2;
  return cap1 < cap2 ? need1 : height - need2;
}

NodeCaption CaptionOf(const Tree& tree, int index) {
  NodeCaption c;
  const TreeNode& node = tree.nodes().at(static_cast<std::size_t>(index));
  switch (node.type) {
    case TreeNode::Type::kTest: {
      const TreeTest& test = tree.tests().at(static_cast<std::size_t>(node.tests.at(0)));
      c.title = test.condition;
      if (std::string p = ShortParams(test.params); !p.empty()) c.lines.push_back(p);
      c.tooltip = ParamsTooltip(test);
      break;
    }
    case TreeNode::Type::kCases: {
      // One line, in branch order: the edges below carry the outcomes in the same order.
      c.tooltip = "The first case that holds picks its branch; none holds: the last.";
      for (std::size_t k = 0; k < node.tests.size(); ++k) {
        const TreeTest& test = tree.tests().at(static_cast<std::size_t>(node.tests[k]));
        c.title += test.condition;
        c.title += " \u00b7 ";
        if (const std::string p = ShortParams(test.params); !p.empty()) {
          std::string line = test.condition;
          line += ": ";
          line += p;
          c.lines.push_back(line);
        }
        c.tooltip += '\n';
        c.tooltip += ParamsTooltip(test);
      }
      c.title += "else";
      break;
    }
    case TreeNode::Type::kLeaf: {
      const TreeLeaf& leaf = tree.leaves().at(static_cast<std::size_t>(node.leaf));
      c.title = leaf.path.empty() ? leaf.name : leaf.path.back();
      c.tooltip = leaf.name;
      if (tree.kind() == TreeKind::kGame) {
        c.lines = WrapWords(CompactSkills(leaf.skills), 14);
        c.tooltip += "\nskills:";
        for (const std::string& s : leaf.skills) c.tooltip += " " + s;
      } else {
        c.lines.push_back(leaf.skill);
        c.tooltip += "\nskill: " + leaf.skill + "\nweights:";
        for (const auto& [map, w] : leaf.weights) c.tooltip += "\n  " + map + " " + Number(w);
      }
      if (!leaf.description.empty()) c.tooltip += "\n" + leaf.description;
      break;
    }
  }
  return c;
}

std::vector<int> ActivePathNodes(const Tree& tree, const std::string& leaf,
                                 const std::vector<std::string>& path) {
  if (leaf.empty() && path.empty()) return {};
  if (const TreeLeaf* l = tree.FindLeaf(leaf); l && l->path == path) return l->path_nodes;
  std::vector<int> out;
  if (tree.nodes().empty()) return out;
  int node = 0;
  out.push_back(node);
  for (const std::string& label : path) {
    int next = -1;
    for (const int c : tree.nodes()[static_cast<std::size_t>(node)].children)
      if (tree.nodes()[static_cast<std::size_t>(c)].label == label) next = c;
    if (next < 0) break;
    node = next;
    out.push_back(node);
  }
  return out;
}

}  // namespace pbs::gui
