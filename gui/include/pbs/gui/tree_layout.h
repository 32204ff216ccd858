// Where the Strategy tab (seed 8.1.2) puts the boxes of a decision tree: a layered tidy layout
// (root at the top or at the left, children in branch order, a parent centred over its
// children), plus what each box says and which nodes a decision's path went through.
// Pure geometry and text: no Qt, no drawing. The widget (tree_view.h) measures the texts, asks
// for a layout, scales it to its area and paints it.
//
// Not for evaluating trees (pbs/core/trees.h does that); the active path comes from the
// decision record's branch labels and leaf name.
#pragma once

#include <string>
#include <vector>

namespace pbs {
class Tree;
}

namespace pbs::gui {

/// A rectangle in layout units (the widget's pixels at scale 1), y downwards.
struct LayoutRect {
  double x = 0, y = 0, width = 0, height = 0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
  /// True when the two share interior area (touching edges do not overlap).
  bool Overlaps(const LayoutRect& o) const {
    return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom();
  }
};

struct LayoutPoint {
  double x = 0, y = 0;
};

/// Where the root sits: at the top (layers are rows) or at the left (layers are columns).
enum class TreeOrientation { kTopDown, kLeftRight };

/// One node to place: its children (indices, in branch order) and the sizes of its box and of
/// the label of the branch that leads to it (zero for the root).
struct LayoutNodeInput {
  std::vector<int> children;
  double box_width = 0, box_height = 0;
  double label_width = 0, label_height = 0;
};

struct LayoutOptions {
  TreeOrientation orientation = TreeOrientation::kTopDown;
  double sibling_gap = 12;  ///< between neighbouring subtrees of one layer
  double layer_gap = 28;    ///< between layers, in addition to the branch labels
  double margin = 8;        ///< around the whole drawing
};

/// One placed node.
struct LayoutNode {
  LayoutRect box;
  /// Where the label of the branch into this node goes: just before the box along the depth
  /// axis (above it top-down, to its left left-right), never over another node or label.
  LayoutRect label;
  /// The edge from the parent: from the middle of the parent's box side (edge_from) to the
  /// start of this node's layer (edge_bend), then straight through the label to the box
  /// (edge_to). Both parts stay inside this node's band, so an edge crosses no other box or
  /// label. The root's three points are its box start.
  LayoutPoint edge_from, edge_bend, edge_to;
  int depth = 0;  ///< 0 for the root
};

struct TreeLayout {
  std::vector<LayoutNode> nodes;  ///< same indices as the input
  double width = 0, height = 0;   ///< of the whole drawing, margins included
};

/// Lays out a tree given as nodes with child indices, nodes[0] the root. Every subtree gets a
/// band of its own across the layers, wide enough for its widest layer; children share their
/// parent's band in order, and a parent is centred over its first and last child (kept inside
/// its band), so no two boxes or labels overlap. Layers are as deep as their deepest box and
/// label. Throws pbs::Error "tree layout: node N: ..." for a child index out of range or a node
/// reached twice (a graph that is not a tree).
TreeLayout LayOutTree(const std::vector<LayoutNodeInput>& nodes, const LayoutOptions& options);

/// What one node's box says.
struct NodeCaption {
  /// Test node: the condition ("our_ball"); cases node: its conditions in order, then "else"
  /// ("transition · in_path · else"); leaf: its own branch label (the last part of its name),
  /// or its full name for a root leaf.
  std::string title;
  /// Test node: its parameters that differ from the plugin's defaults ("closest=true"), when
  /// short; cases node: the same per case that has some ("our_ball: closest=true"); leaf: its
  /// skills ("Defend Cover×4" for a game leaf, wrapped when long; a player state's skill hint).
  std::vector<std::string> lines;
  std::string tooltip;  ///< everything: the full leaf name, all parameters, the description
};

/// The caption of node `index` of `tree`.
NodeCaption CaptionOf(const Tree& tree, int index);

/// A multiset of skills in short form: runs of one name counted, "Defend Move×4".
std::string CompactSkills(const std::vector<std::string>& skills);

/// `text` cut at spaces into lines of at most `max_chars` characters (UTF-8 code points; a
/// longer word gets a line of its own), so wide leaves do not widen the whole tree.
std::vector<std::string> WrapWords(const std::string& text, std::size_t max_chars);

/// Two trees drawn one above the other in panes `width` wide sharing `height`: the height of the
/// first pane that makes the smaller of their scales largest. A tree `w` x `h` is drawn at
/// min(max_scale, width / w, pane / h); what neither can use is shared evenly.
double StackedSplit(double width, double height, double first_w, double first_h, double second_w,
                    double second_h, double max_scale);

/// The nodes a decision went through, root first: the leaf called `leaf` when the tree has it
/// and its path is `path`, else the nodes reached by following the branch labels of `path` from
/// the root as far as they match (a decision of a tree since reloaded). Empty for an empty leaf
/// and path (the goalkeeper has no player state).
std::vector<int> ActivePathNodes(const Tree& tree, const std::string& leaf,
                                 const std::vector<std::string>& path);

}  // namespace pbs::gui
