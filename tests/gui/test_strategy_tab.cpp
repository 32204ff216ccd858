// The Strategy tab (seed 8.1.2): the tree layout never overlaps and keeps branch order; the
// boxes say what the tree file says; the decision's paths are pink (and only they) on a seeded
// match, for the game and for each selected robot; the goalkeeper has none; a tree file edited
// on disk is drawn again after the reload, and a refused edit is shown.
#include <QApplication>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableWidget>
#include <QTest>
#include <filesystem>
#include <fstream>
#include <set>

#include "gui_test_util.h"
#include "pbs/core/config.h"
#include "pbs/core/error.h"
#include "pbs/core/plugin_host.h"
#include "pbs/core/trees.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/tabs.h"
#include "pbs/gui/tree_layout.h"
#include "pbs/gui/tree_view.h"

namespace pbs::gui {
namespace {

namespace fs = std::filesystem;
using test::SimWindow;

// ---------------------------------------------------------------------------------------------
// Layout (pure geometry).

// A tree of 3 layers with uneven boxes and labels: 0 -> {1, 2, 3}, 1 -> {4, 5}, 3 -> {6, 7, 8}.
std::vector<LayoutNodeInput> Sample() {
  std::vector<LayoutNodeInput> n(9);
  n[0].children = {1, 2, 3};
  n[1].children = {4, 5};
  n[3].children = {6, 7, 8};
  for (std::size_t i = 0; i < n.size(); ++i) {
    n[i].box_width = 40 + 17.0 * static_cast<double>((i * 7) % 5);
    n[i].box_height = 20 + 9.0 * static_cast<double>(i % 3);
    if (i > 0) {
      n[i].label_width = 25 + 11.0 * static_cast<double>((i * 3) % 4);
      n[i].label_height = 12;
    }
  }
  n[2].box_width = 260;  // a wide leaf between two subtrees
  return n;
}

void ExpectTidy(const std::vector<LayoutNodeInput>& in, const TreeLayout& out,
                TreeOrientation orientation) {
  ASSERT_EQ(out.nodes.size(), in.size());
  std::vector<LayoutRect> rects;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const LayoutNode& n = out.nodes[i];
    EXPECT_DOUBLE_EQ(n.box.width, in[i].box_width) << i;
    EXPECT_DOUBLE_EQ(n.box.height, in[i].box_height) << i;
    EXPECT_GE(n.box.x, 0) << i;
    EXPECT_GE(n.box.y, 0) << i;
    EXPECT_LE(n.box.right(), out.width) << i;
    EXPECT_LE(n.box.bottom(), out.height) << i;
    rects.push_back(n.box);
    if (i > 0) rects.push_back(n.label);
  }
  for (std::size_t a = 0; a < rects.size(); ++a)
    for (std::size_t b = a + 1; b < rects.size(); ++b)
      EXPECT_FALSE(rects[a].Overlaps(rects[b])) << "rects " << a << " and " << b;
  const bool top_down = orientation == TreeOrientation::kTopDown;
  auto breadth = [&](const LayoutRect& r) {
    return top_down ? r.x + r.width / 2 : r.y + r.height / 2;
  };
  auto depth_start = [&](const LayoutRect& r) { return top_down ? r.y : r.x; };
  auto depth_end = [&](const LayoutRect& r) { return top_down ? r.bottom() : r.right(); };
  for (std::size_t p = 0; p < in.size(); ++p) {
    const std::vector<int>& kids = in[p].children;
    for (std::size_t k = 0; k < kids.size(); ++k) {
      const LayoutNode& c = out.nodes[static_cast<std::size_t>(kids[k])];
      EXPECT_EQ(c.depth, out.nodes[p].depth + 1);
      // Deeper than the parent, label before the box, edge from the parent's side.
      EXPECT_GT(depth_start(c.box), depth_end(out.nodes[p].box));
      EXPECT_LE(depth_end(c.label), depth_start(c.box));
      EXPECT_DOUBLE_EQ(top_down ? c.edge_from.y : c.edge_from.x, depth_end(out.nodes[p].box));
      EXPECT_DOUBLE_EQ(top_down ? c.edge_to.y : c.edge_to.x, depth_start(c.box));
      // Children in branch order along the layer.
      if (k > 0) {
        EXPECT_LT(breadth(out.nodes[static_cast<std::size_t>(kids[k - 1])].box), breadth(c.box));
      }
    }
  }
}

TEST(StrategyTabLayout, PlacesEveryNodeInBranchOrderWithoutOverlaps) {
  const std::vector<LayoutNodeInput> in = Sample();
  for (const TreeOrientation o : {TreeOrientation::kTopDown, TreeOrientation::kLeftRight}) {
    LayoutOptions options;
    options.orientation = o;
    const TreeLayout out = LayOutTree(in, options);
    ExpectTidy(in, out, o);
  }
  // Top-down, the parent sits over its children: node 1 between 4 and 5.
  const TreeLayout out = LayOutTree(in, {});
  const double c1 = out.nodes[1].box.x + out.nodes[1].box.width / 2;
  EXPECT_GT(c1, out.nodes[4].box.x + out.nodes[4].box.width / 2);
  EXPECT_LT(c1, out.nodes[5].box.x + out.nodes[5].box.width / 2);
  // Left-right swaps the axes: the root is at the left, its children to the right of it.
  LayoutOptions lr;
  lr.orientation = TreeOrientation::kLeftRight;
  const TreeLayout side = LayOutTree(in, lr);
  EXPECT_GT(side.nodes[1].box.x, side.nodes[0].box.right());
  EXPECT_LT(side.nodes[1].box.y, side.nodes[3].box.y);
}

TEST(StrategyTabLayout, OneNodeAndAWideParent) {
  std::vector<LayoutNodeInput> in(1);
  in[0].box_width = 50;
  in[0].box_height = 20;
  LayoutOptions options;
  options.margin = 5;
  const TreeLayout one = LayOutTree(in, options);
  EXPECT_DOUBLE_EQ(one.width, 60);
  EXPECT_DOUBLE_EQ(one.height, 30);
  EXPECT_DOUBLE_EQ(one.nodes[0].box.x, 5);
  // A parent wider than its children keeps them under its middle.
  in[0].box_width = 300;
  in[0].children = {1, 2};
  in.resize(3);
  in[1].box_width = in[2].box_width = 30;
  in[1].box_height = in[2].box_height = 10;
  const TreeLayout wide = LayOutTree(in, options);
  ExpectTidy(in, wide, TreeOrientation::kTopDown);
  EXPECT_DOUBLE_EQ(wide.width, 310);
  const double mid = (wide.nodes[1].box.x + wide.nodes[2].box.right()) / 2;
  EXPECT_DOUBLE_EQ(mid, 155);
}

TEST(StrategyTabLayout, RefusesWhatIsNotATree) {
  std::vector<LayoutNodeInput> in(3);
  auto lay = [&in] { return LayOutTree(in, {}); };
  in[0].children = {1, 5};
  EXPECT_THROW_MSG(lay(), pbs::Error,
                   "tree layout: node 0: child 5 is not a node \\(there are 3\\)");
  in[0].children = {1, 2};
  in[1].children = {2};
  EXPECT_THROW_MSG(lay(), pbs::Error, "tree layout: node 2: reached twice");
  in[0].children = {1};
  in[1].children = {};
  EXPECT_THROW_MSG(lay(), pbs::Error, "tree layout: node 2: not reachable");
}

// The shipped trees, loaded with the real plugins.
struct ShippedTrees {
  ShippedTrees() {
    config = LoadStrategyConfig(std::string(PBS_SOURCE_DIR) + "/config/strategy.json");
    host.ScanDir(PBS_BUILD_PLUGIN_DIR, true);
    TreeOptions options{&host, host.Names(sdk::PluginKind::kBaseMap), &config.plugin_params,
                        nullptr};
    game = Tree::Load(config.game_tree, TreeKind::kGame, options);
    player = Tree::Load(config.player_tree, TreeKind::kPlayer, options);
  }
  int NodeOfLeaf(const Tree& t, const std::string& name) const {
    const TreeLeaf* leaf = t.FindLeaf(name);
    EXPECT_NE(leaf, nullptr) << name;
    return leaf ? leaf->path_nodes.back() : -1;
  }
  StrategyConfig config;
  PluginHost host;
  std::shared_ptr<const Tree> game, player;
};

TEST(StrategyTabLayout, ShippedTreesLayOutWithoutOverlaps) {
  const ShippedTrees t;
  for (const Tree* tree : {t.game.get(), t.player.get()}) {
    std::vector<LayoutNodeInput> in;
    for (std::size_t i = 0; i < tree->nodes().size(); ++i) {
      const NodeCaption c = CaptionOf(*tree, static_cast<int>(i));
      LayoutNodeInput n;
      n.children = tree->nodes()[i].children;
      std::size_t chars = c.title.size();
      for (const std::string& l : c.lines) chars = std::max(chars, l.size());
      n.box_width = 7.0 * static_cast<double>(chars) + 14;
      n.box_height = 16.0 * static_cast<double>(1 + c.lines.size()) + 8;
      n.label_width = 7.0 * static_cast<double>(tree->nodes()[i].label.size());
      n.label_height = tree->nodes()[i].label.empty() ? 0 : 14;
      in.push_back(n);
    }
    for (const TreeOrientation o : {TreeOrientation::kTopDown, TreeOrientation::kLeftRight}) {
      LayoutOptions options;
      options.orientation = o;
      ExpectTidy(in, LayOutTree(in, options), o);
    }
  }
}

TEST(StrategyTabLayout, CaptionsSayWhatTheTreeFileSays) {
  const ShippedTrees t;
  EXPECT_EQ(CompactSkills({"Defend", "Cover", "Cover", "Cover", "Cover"}), "Defend Cover\u00d74");
  EXPECT_EQ(CompactSkills({"Defend", "Kick", "Receive", "Move", "Move"}),
            "Defend Kick Receive Move\u00d72");
  EXPECT_EQ(CompactSkills({}), "");

  const NodeCaption root = CaptionOf(*t.game, 0);
  EXPECT_EQ(root.title, "ball");
  EXPECT_TRUE(root.lines.empty());  // no parameter set away from its default
  const NodeCaption opponent =
      CaptionOf(*t.game, t.NodeOfLeaf(*t.game, "!Ball/KnownBall/Opponent"));
  EXPECT_EQ(opponent.title, "Opponent");
  EXPECT_EQ(opponent.lines, std::vector<std::string>{"Defend Cover\u00d74"});
  EXPECT_NE(opponent.tooltip.find("The opponent has the ball"), std::string::npos);
  // The cases node under KnownBall: its conditions in order, our_ball's own parameter shown.
  const int known =
      t.game->nodes()[static_cast<std::size_t>(t.NodeOfLeaf(*t.game, "!Ball/KnownBall/Opponent"))]
          .parent;
  const NodeCaption cases = CaptionOf(*t.game, known);
  EXPECT_EQ(cases.title, "transition \u00b7 free \u00b7 our_ball \u00b7 else");
  EXPECT_EQ(cases.lines, std::vector<std::string>{"our_ball: closest=true"});

  const NodeCaption pass =
      CaptionOf(*t.player, t.NodeOfLeaf(*t.player, "OurBall/InPath/MyBall/Pass"));
  EXPECT_EQ(pass.title, "Pass");
  EXPECT_EQ(pass.lines, std::vector<std::string>{"Kick"});
  EXPECT_NE(pass.tooltip.find("ideal_pass 0.6"), std::string::npos);
}

TEST(StrategyTabLayout, WrapsWordsByCharacters) {
  EXPECT_EQ(WrapWords("Defend Attack Cover\u00d73", 14),
            (std::vector<std::string>{"Defend Attack", "Cover\u00d73"}));
  EXPECT_EQ(WrapWords("Defend Cover\u00d74", 14), std::vector<std::string>{"Defend Cover\u00d74"});
  EXPECT_EQ(WrapWords("a  verylongwordindeed b", 5),
            (std::vector<std::string>{"a", "verylongwordindeed", "b"}));
  EXPECT_TRUE(WrapWords("", 5).empty());
}

TEST(StrategyTabLayout, StackedTreesShareTheHeightForTheLargerScale) {
  // Both limited by height: shared in proportion, the same scale for both.
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 300, 100, 100, 100, 200, 2), 100);
  // The first is limited by the width (1000 / 2000 = 0.5): it gets 0.5 x 200, the rest goes to
  // the second.
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 600, 2000, 200, 500, 400, 1.5), 100);
  // The same the other way round.
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 600, 500, 400, 2000, 200, 1.5), 500);
  // Both limited (by width or the largest scale): what is left is shared evenly.
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 1000, 2000, 100, 2000, 100, 1.5), 500);
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 1000, 2000, 100, 500, 100, 1.5),
                   50 + (1000 - 50 - 150) / 2.0);
  EXPECT_DOUBLE_EQ(StackedSplit(1000, 300, 0, 0, 100, 100, 1), 150);  // no tree yet
}

TEST(StrategyTabLayout, ActivePathFollowsTheDecision) {
  const ShippedTrees t;
  const TreeLeaf* leaf = t.game->FindLeaf("!Ball/KnownBall/Free");
  ASSERT_NE(leaf, nullptr);
  EXPECT_EQ(ActivePathNodes(*t.game, leaf->name, leaf->path), leaf->path_nodes);
  // A decision of an older tree: as far as its branch labels go.
  const std::vector<int> part = ActivePathNodes(*t.game, "!Ball/Gone", {"!Ball", "Gone"});
  ASSERT_EQ(part.size(), 2u);
  EXPECT_EQ(part[0], 0);
  EXPECT_EQ(t.game->nodes()[static_cast<std::size_t>(part[1])].label, "!Ball");
  EXPECT_TRUE(ActivePathNodes(*t.player, "", {}).empty());  // the goalkeeper
}

// ---------------------------------------------------------------------------------------------
// The tab in the window.

TreeView* View(MainWindow& w, const char* name) {
  Tab* tab = w.tab("Strategy");
  EXPECT_NE(tab, nullptr);
  auto* v = tab ? tab->findChild<TreeView*>(name) : nullptr;
  EXPECT_NE(v, nullptr) << name;
  return v;
}

QString Title(TreeView* view) {
  // The label above the view's scroll area.
  QWidget* pane = view->parentWidget()->parentWidget()->parentWidget();
  auto* label = pane->findChild<QLabel*>();
  return label ? label->text() : QString();
}

// Share of the box's pixels that are exactly the active pink.
double PinkShare(TreeView* view, int node) {
  const QImage image = view->grab().toImage();
  const QRect r = view->NodeRect(node).toAlignedRect().intersected(image.rect());
  int pink = 0, all = 0;
  const QRgb want = TreeView::ActiveFill().rgb();
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x, ++all)
      if ((image.pixel(x, y) & 0xFFFFFF) == (want & 0xFFFFFF)) ++pink;
  return all ? static_cast<double>(pink) / all : 0;
}

// The node indices the branch labels lead to, found in the test from the tree's nodes.
std::vector<int> Walk(const Tree& tree, const std::vector<std::string>& path) {
  std::vector<int> out{0};
  for (const std::string& label : path) {
    int next = -1;
    for (const int c : tree.nodes()[static_cast<std::size_t>(out.back())].children)
      if (tree.nodes()[static_cast<std::size_t>(c)].label == label) next = c;
    EXPECT_GE(next, 0) << label;
    if (next < 0) break;
    out.push_back(next);
  }
  return out;
}

void ExpectPinkExactly(TreeView* view, const std::vector<int>& active) {
  const std::set<int> on(active.begin(), active.end());
  for (int i = 0; i < static_cast<int>(view->tree()->nodes().size()); ++i) {
    if (on.count(i))
      EXPECT_GT(PinkShare(view, i), 0.3) << view->objectName().toStdString() << " node " << i;
    else
      EXPECT_EQ(PinkShare(view, i), 0) << view->objectName().toStdString() << " node " << i;
  }
}

void ShowStrategy(SimWindow& s) {
  QTest::keyClick(s.window.get(), Qt::Key_F2);
  ASSERT_TRUE(s.window->tabs()->currentWidget() == s.window->tab("Strategy"));
}

TEST(StrategyTab, DrawsBothTreesAtBothScreenSizes) {
  SimWindow s(7);
  ShowStrategy(s);
  s.Tick(250);
  TreeView* game = View(*s.window, "game-tree");
  TreeView* player = View(*s.window, "player-tree");
  ASSERT_TRUE(game->tree() && player->tree());
  EXPECT_EQ(game->tree()->kind(), TreeKind::kGame);
  EXPECT_EQ(player->tree()->kind(), TreeKind::kPlayer);
  auto* table = s.window->tab("Strategy")->findChild<QTableWidget*>("robot-states");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->rowCount(), 5);
  const DecisionView d(s.runner->frame()->decision);
  auto* leaf = s.window->tab("Strategy")->findChild<QLabel*>("game-leaf");
  EXPECT_TRUE(leaf->text().contains(QString::fromStdString(d.game_leaf())));
  for (const auto& [w, h] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    s.window->resize(w, h);
    QApplication::processEvents();
    s.Refresh();
    const QImage shot =
        test::Shot(*s.window, "strategy-" + std::to_string(w) + "x" + std::to_string(h));
    EXPECT_GT(test::DistinctColours(shot), 20);
    // Every box is inside its view and no two boxes overlap as drawn.
    for (TreeView* v : {game, player}) {
      EXPECT_GE(v->scale(), TreeView::kMinScale);
      for (int i = 0; i < static_cast<int>(v->tree()->nodes().size()); ++i) {
        EXPECT_TRUE(v->rect().contains(v->NodeRect(i).toAlignedRect())) << i;
        for (int j = i + 1; j < static_cast<int>(v->tree()->nodes().size()); ++j)
          EXPECT_FALSE(v->NodeRect(i).intersects(v->NodeRect(j))) << i << " " << j;
      }
    }
  }
}

TEST(StrategyTab, ScrollsBelowTheSmallestScale) {
  SimWindow s(7);
  ShowStrategy(s);
  s.Tick(5);
  s.window->resize(800, 480);
  QApplication::processEvents();
  s.Refresh();
  TreeView* game = View(*s.window, "game-tree");
  ASSERT_TRUE(game->tree());
  EXPECT_NEAR(game->scale(), TreeView::kMinScale, 0.01);  // its smallest size, rounded up
  auto* scroll = qobject_cast<QScrollArea*>(game->parentWidget()->parentWidget());
  ASSERT_NE(scroll, nullptr);
  EXPECT_GT(game->width(), scroll->viewport()->width());
  EXPECT_TRUE(scroll->horizontalScrollBar()->isVisible());
  // The hover text of a box says everything about it.
  const QRectF root = game->NodeRect(0);
  EXPECT_NE(game->caption(0).tooltip.find("ball"), std::string::npos);
  EXPECT_EQ(game->NodeAt(root.center()), 0);
  EXPECT_EQ(game->NodeAt(QPointF(-5, -5)), -1);
}

TEST(StrategyTab, TheDecisionsPathsArePink) {
  SimWindow s(3);
  ShowStrategy(s);
  TreeView* game = View(*s.window, "game-tree");
  TreeView* player = View(*s.window, "player-tree");
  std::set<std::string> leaves_seen;
  for (int round = 0; round < 4; ++round) {
    s.Tick(60);
    const DecisionView d(s.runner->frame()->decision);
    ASSERT_FALSE(d.game_leaf().empty());
    const std::vector<int> expect = Walk(*game->tree(), d.game_path());
    EXPECT_EQ(game->active_nodes(), expect);
    const TreeNode& last = game->tree()->nodes()[static_cast<std::size_t>(expect.back())];
    ASSERT_EQ(last.type, TreeNode::Type::kLeaf);
    EXPECT_EQ(game->tree()->leaves()[static_cast<std::size_t>(last.leaf)].name, d.game_leaf());
    leaves_seen.insert(d.game_leaf());
    ExpectPinkExactly(game, expect);
    // Robot 1 is selected (the window's default): the goalkeeper, no player path.
    EXPECT_TRUE(player->active_nodes().empty());
    ExpectPinkExactly(player, {});
  }
  // Live: the path moved with the match.
  EXPECT_GE(leaves_seen.size(), 2u);
}

TEST(StrategyTab, SelectingARobotShowsItsPlayerPath) {
  SimWindow s(5);
  ShowStrategy(s);
  s.Tick(200);
  TreeView* player = View(*s.window, "player-tree");
  const DecisionView d(s.runner->frame()->decision);
  ASSERT_NE(d.robot(1), nullptr);
  EXPECT_TRUE(d.robot(1)->goalkeeper);
  EXPECT_TRUE(Title(player).contains("goalkeeper has no player state"));
  for (int id = 2; id <= 5; ++id) {
    QTest::keyClick(s.window.get(), static_cast<Qt::Key>(Qt::Key_0 + id));
    ASSERT_EQ(s.window->controller().selected_robot(), id);
    const RobotView* r = d.robot(id);
    ASSERT_NE(r, nullptr);
    ASSERT_FALSE(r->player_state.empty());
    const std::vector<int> expect = Walk(*player->tree(), r->player_path);
    EXPECT_EQ(player->active_nodes(), expect) << "robot " << id;
    const TreeNode& last = player->tree()->nodes()[static_cast<std::size_t>(expect.back())];
    EXPECT_EQ(player->tree()->leaves()[static_cast<std::size_t>(last.leaf)].name, r->player_state);
    EXPECT_TRUE(Title(player).contains(QString("robot %1").arg(id)));
    EXPECT_TRUE(Title(player).contains(QString::fromStdString(r->player_state)));
    ExpectPinkExactly(player, expect);
    if (id == 3) {
      QApplication::processEvents();  // the side panel's new rows and lines are laid out
      test::Shot(*s.window, "strategy-robot-3");
    }
  }
  // A row of the table selects its robot too; back to the goalkeeper: nothing pink.
  auto* table = s.window->tab("Strategy")->findChild<QTableWidget*>("robot-states");
  ASSERT_NE(table, nullptr);
  const QRect row0 = table->visualItemRect(table->item(0, 1));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, row0.center());
  EXPECT_EQ(s.window->controller().selected_robot(), d.team()[0].id);
  if (d.team()[0].goalkeeper) {
    EXPECT_TRUE(player->active_nodes().empty());
    ExpectPinkExactly(player, {});
  }
  if (HasFailure()) test::Shot(*s.window, "strategy-select-failure");
}

// A match on a copy of the shipped player tree, so the test can edit it.
struct EditedTrees {
  test::TreeCopy trees{"gui-strategy"};
  test::SimWindow sim{test::SimOptions(2, trees.config_path)};
  MainWindow* window = sim.window.get();
};

TEST(StrategyTab, ATreeEditedOnDiskIsDrawnAgain) {
  EditedTrees e;
  QTest::keyClick(e.window, Qt::Key_F2);
  e.sim.Tick(30);
  TreeView* player = View(*e.window, "player-tree");
  ASSERT_TRUE(player->tree());
  const std::uint64_t before = player->tree()->serial();
  const int layouts = player->layouts();
  const int roam = [&] {
    const TreeLeaf* l = player->tree()->FindLeaf("!OurBall/!NearBall/!Defending");
    return l ? l->path_nodes.back() : -1;
  }();
  ASSERT_GE(roam, 0);
  EXPECT_EQ(player->caption(roam).lines, std::vector<std::string>{"Move"});

  // The leaf "!Defending" now hints Attack; the source re-reads its files every 25 ticks.
  Json j = LoadJsonFile(e.trees.player);
  j["!OurBall"]["!NearBall"]["!Defending"]["skill"] = "Attack";
  e.trees.Write(j.dump(2));
  e.sim.Tick(30);
  ASSERT_NE(player->tree()->serial(), before);
  EXPECT_EQ(player->layouts(), layouts + 1);
  EXPECT_EQ(player->caption(roam).lines, std::vector<std::string>{"Attack"});
  auto* error = e.window->tab("Strategy")->findChild<QLabel*>("tree-error");
  ASSERT_NE(error, nullptr);
  EXPECT_TRUE(error->text().isEmpty());

  // A refused edit keeps the tree drawn and says why.
  const std::uint64_t good = player->tree()->serial();
  j["!OurBall"]["!NearBall"]["!Defending"]["skill"] = "Dance";
  e.trees.Write(j.dump(2));
  e.sim.Tick(30);
  EXPECT_EQ(player->tree()->serial(), good);
  EXPECT_TRUE(error->text().contains("player.json")) << error->text().toStdString();
  EXPECT_TRUE(error->text().contains("Dance")) << error->text().toStdString();
}

}  // namespace
}  // namespace pbs::gui
