// The Heat Maps tab (F3): it renders the selected robot's map at the grid's resolution; a
// trackbar changes the map where its base map acts and nowhere else; Save writes the weights to
// the user's copy of the shipped tree (everything else kept, the shipped file untouched, the
// replaced file kept as .bak) and a new source on the config beside it reads them back; Save As
// writes where its file dialog says; a tree that is the user's own is saved back to itself; a
// file edited on disk moves the trackbars; the checkbox + dropdown show another state's map; a
// refused edit says why. Every test runs on its own copy of trees/player.json, or on the shipped
// one with XDG_CONFIG_HOME pointed at a fresh folder (the shipped file is never written).
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <thread>

#include "core/faulty_config.h"
#include "gui_test_util.h"
#include "pbs/core/heat_map.h"
#include "pbs/core/strategy.h"
#include "pbs/gui/field_widget.h"
#include "pbs/gui/json_view.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using TreeCopy = test::TreeCopy;

/// XDG_CONFIG_HOME pointed at a fresh folder for one test (put back after): the user's folder
/// Save writes a shipped tree to.
struct UserFolder {
  UserFolder() : dir(test::FreshDir("gui-user", "config")), xdg("XDG_CONFIG_HOME", dir.string()) {}
  std::string player() const { return (dir / "pbs/trees/player.json").string(); }
  std::string config() const { return (dir / "pbs/trees/player.config.json").string(); }
  fs::path dir;
  test::ScopedEnv xdg;
};

// The embedded match (seeded, stepped by the test) on a TreeCopy, showing the Heat Maps tab.
struct HeatWindow : test::SimWindow {
  explicit HeatWindow(const TreeCopy& trees, std::uint32_t seed = 7)
      : SimWindow(test::SimOptions(seed, trees.config_path)) {}
  /// On a config ("": the shipped one, whose tree is the shipped trees/player.json).
  explicit HeatWindow(const std::string& config, std::uint32_t seed = 7)
      : SimWindow(test::SimOptions(seed, config)) {}
  /// Switches to F3, selects the first field robot with a map and shows it.
  int OpenWithMap() {
    QTest::keyClick(window.get(), Qt::Key_F3);
    EXPECT_EQ(window->tabs()->currentWidget(), window->tab("Heat"));
    for (int id = 1; id <= 5; ++id) {
      window->controller().SelectRobot(id);
      Refresh();
      if (frame().has_map) return id;
    }
    ADD_FAILURE() << "no robot has a heat map";
    return 0;
  }
  template <typename T>
  T* Find(const QString& name) const {
    auto* w = window->findChild<T*>(name);
    EXPECT_NE(w, nullptr) << name.toStdString();
    return w;
  }
  FieldWidget* field() const { return Find<FieldWidget>("heat-field"); }
  QSlider* slider(const std::string& map) const {
    return Find<QSlider>(QString::fromStdString("heat-weight-" + map));
  }
  QString text(const QString& name) const { return Find<QLabel>(name)->text(); }
  /// Chooses `map` in the map-parameter dropdown; its trackbar for parameter `name`.
  QSlider* ParamSlider(const std::string& map, const std::string& name) {
    QComboBox* maps = Find<QComboBox>("heat-param-map");
    EXPECT_TRUE(maps && maps->isVisible());
    if (!maps) return nullptr;
    maps->setCurrentIndex(maps->findText(QString::fromStdString(map)));
    EXPECT_EQ(maps->currentText().toStdString(), map);
    return Find<QSlider>(QString::fromStdString("heat-param-" + map + "-" + name));
  }
  QString ParamValue(const std::string& map, const std::string& name) const {
    return text(QString::fromStdString("heat-param-value-" + map + "-" + name));
  }
  HeatMapEngine& engine() { return runner->source().strategy()->heat_maps(); }
  /// The edit reaches the worker, its precomputation ends, the next frame has it in use.
  void ApplyParams() {
    Refresh();
    engine().WaitForParams();
    Refresh();
  }
  /// Shows player state `state` through the checkbox and the dropdown.
  void ChooseState(const std::string& state) {
    Find<QCheckBox>("heat-other-state")->setChecked(true);
    QComboBox* box = Find<QComboBox>("heat-state");
    const int i = box->findText(QString::fromStdString(state));
    ASSERT_GE(i, 0) << state;
    box->setCurrentIndex(i);
    Refresh();
    ASSERT_EQ(frame().tuning.shown_state, state);
  }
};

double WeightOf(const Frame& f, const std::string& map) {
  for (const auto& [m, w] : f.tuning.shown_weights)
    if (m == map) return w;
  return 0;
}

// A state of the tree whose leaf names `map` with a weight strictly between 0 and 1.
std::string StateWithPartialWeight(const Frame& f, HeatWindow& w, const std::string& map) {
  for (const std::string& s : std::vector<std::string>(f.tuning.player_states)) {
    w.ChooseState(s);
    const double v = WeightOf(w.frame(), map);
    if (v > 0.05 && v < 0.95) return s;
  }
  return "";
}

// The JSON pointer of player state `state`'s leaf ("" when none): its name is the branch labels
// on the way, each a key of a test node or of one of its cases.
std::string LeafPointer(const Json& node, const std::string& state, const std::string& at = "") {
  if (!node.is_object()) return "";
  const std::size_t slash = state.find('/');
  const std::string part = state.substr(0, slash);
  if (node.contains(part))
    return slash == std::string::npos
               ? at + "/" + part
               : LeafPointer(node.at(part), state.substr(slash + 1), at + "/" + part);
  if (node.contains("cases"))
    for (std::size_t i = 0; i < node.at("cases").size(); ++i) {
      const std::string p =
          LeafPointer(node.at("cases")[i], state, at + "/cases/" + std::to_string(i));
      if (!p.empty()) return p;
    }
  return "";
}

TEST(HeatMapTab, RendersTheSelectedRobotsMapAtGridResolution) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(250);  // ten seconds in: robots spread over the field
  const int id = w.OpenWithMap();
  ASSERT_GT(id, 0);
  const Frame& f = w.frame();
  EXPECT_EQ(f.map_robot, id);
  const QImage& image = w.field()->heat_map_image();
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), f.map.grid.cols);  // one pixel per cell
  EXPECT_EQ(image.height(), f.map.grid.rows);
  EXPECT_GT(test::DistinctColours(image, 1), 50);
  // Its own state, named above the field, with a trackbar per base map showing its weights.
  EXPECT_TRUE(w.text("heat-notice").contains(QString::fromStdString(f.map.player_state)))
      << w.text("heat-notice").toStdString();
  EXPECT_EQ(f.tuning.shown_state, f.map.player_state);
  ASSERT_FALSE(f.tuning.base_maps.empty());
  for (const std::string& map : f.tuning.base_maps) {
    QSlider* s = w.slider(map);
    ASSERT_NE(s, nullptr);
    EXPECT_TRUE(s->isEnabled());
    EXPECT_TRUE(s->isVisible());
    EXPECT_EQ(s->value(), std::lround(WeightOf(f, map) * 100)) << map;
    EXPECT_EQ(w.text(QString::fromStdString("heat-weight-value-" + map)).toDouble(),
              WeightOf(f, map));
  }
  EXPECT_EQ(w.text("heat-modified"), "as in the file");
  // The value under the cursor, from the map's cell there.
  const sdk::Vec2 at{1.05, -2.05};
  QMouseEvent move(QEvent::MouseMove, w.field()->ToWidget(at),
                   w.field()->mapToGlobal(w.field()->ToWidget(at)), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(w.field(), &move);
  const sdk::GridSpec& g = f.map.grid;
  const int c = static_cast<int>(std::floor((at.x - g.origin_x) / g.cell_m));
  const int r = static_cast<int>(std::floor((at.y - g.origin_y) / g.cell_m));
  const float v = f.map.values[static_cast<std::size_t>(r * g.cols + c)];
  EXPECT_TRUE(w.text("heat-hover").endsWith(QString::number(static_cast<double>(v), 'f', 3)))
      << w.text("heat-hover").toStdString() << " vs " << v;

  for (const auto& [width, height] : {std::pair{1920, 1080}, std::pair{1280, 720}}) {
    w.window->resize(width, height);
    QApplication::processEvents();
    w.Refresh();
    const QImage shot =
        test::Shot(*w.window, "heat-map-" + std::to_string(width) + "x" + std::to_string(height));
    EXPECT_GT(test::DistinctColours(shot), 50);
    // The field takes most of the tab at either size.
    EXPECT_GT(w.field()->width(), width / 2);
  }
}

// A map parameter's trackbar: the opponents' circles' radius doubled reaches the strategy's engine
// through its background precomputation, reshapes the map (warmer or colder cells farther from
// the opponents) and shows as a config entry; a second trackbar of the same map keeps the first
// one's value (the map's values go as the trackbars show them).
TEST(HeatMapTab, ParameterTrackbarReshapesTheMapThroughTheBackgroundPrecomputation) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(250);
  ASSERT_GT(w.OpenWithMap(), 0);
  const std::string map = "opponents_circle";
  const std::string state = StateWithPartialWeight(w.frame(), w, map);
  ASSERT_FALSE(state.empty());
  QSlider* radius = w.ParamSlider(map, "radius_m");
  QSlider* beta = w.ParamSlider(map, "beta");
  ASSERT_TRUE(radius && beta);
  EXPECT_EQ(w.ParamValue(map, "radius_m"), "3");
  EXPECT_TRUE(w.text("heat-param-config").contains("\"beta\": 1}"))  // as in use, not rounded
      << w.text("heat-param-config").toStdString();
  const QImage before = w.field()->heat_map_image().copy();
  HeatMapEngine& engine = w.engine();
  const int index = engine.IndexOf(map);
  ASSERT_GE(index, 0);

  radius->setValue(596);  // [0.1, 10] m in 1000 steps: 6.0004 m
  // The worker takes the edit; the engine's own thread precomputes it, and the frames (no tick:
  // as a paused window) swap it in once it is done.
  w.Refresh();
  for (int i = 0;
       i < 300 && (w.frame().map_params_pending || engine.params(index).Get("radius_m") != 6.0004);
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    w.Refresh();
  }
  EXPECT_EQ(engine.params(index).Get("radius_m"), 6.0004);  // a step, as a config writes it
  EXPECT_EQ(engine.params(index).Get("beta"), 1.0);  // untouched: not its trackbar's rounding
  EXPECT_FALSE(w.frame().map_params_pending);
  const QImage after = w.field()->heat_map_image().copy();
  ASSERT_EQ(after.size(), before.size());
  EXPECT_NE(after, before);
  EXPECT_EQ(w.ParamValue(map, "radius_m"), "6");
  EXPECT_TRUE(w.text("heat-param-config").startsWith("{\"plugins\": {\"opponents_circle\": {"))
      << w.text("heat-param-config").toStdString();
  EXPECT_TRUE(w.text("heat-param-config").contains("\"radius_m\": 6.0004,"))
      << w.text("heat-param-config").toStdString();

  beta->setValue(beta->maximum());  // the top step is the maximum exactly; the radius stays
  w.ApplyParams();
  EXPECT_EQ(engine.params(index).Get("beta"), 10.0);
  EXPECT_EQ(engine.params(index).Get("radius_m"), 6.0004);
  EXPECT_EQ(radius->value(), 596);
}

// "Save parameters" until the tab says how it went.
QString SaveParams(HeatWindow& w) {
  QTest::mouseClick(w.Find<QPushButton>("heat-param-save"), Qt::LeftButton);
  for (int i = 0; i < 100 && !w.text("heat-result").contains("parameters"); ++i) w.Refresh();
  return w.text("heat-result");
}

// On a config of the user's own, Save parameters writes the chosen map's values in use into it
// (the rest kept, the old file as .bak); a new window on that config starts with them.
TEST(HeatMapTab, SaveParametersWritesTheValuesInUseIntoTheUsersConfig) {
  TreeCopy trees;
  const Json before = LoadJsonFile(trees.config_path);
  {
    HeatWindow w(trees);
    w.Tick(50);
    ASSERT_GT(w.OpenWithMap(), 0);
    const std::string map = "opponents_circle";
    QSlider* radius = w.ParamSlider(map, "radius_m");
    ASSERT_NE(radius, nullptr);
    EXPECT_EQ(w.frame().strategy_config_file, trees.config_path);
    EXPECT_TRUE(w.Find<QPushButton>("heat-param-save")
                    ->toolTip()
                    .contains("into " + QString::fromStdString(trees.config_path) + " "));
    EXPECT_TRUE(w.Find<QPushButton>("heat-param-save")->isEnabled());
    // Clicked at once: the edit reaches the worker first, and the save waits for it.
    radius->setValue(596);  // 6.0004 m
    EXPECT_EQ(SaveParams(w).toStdString(), "saved the parameters of opponents_circle to " +
                                               trees.config_path + " (the old file kept as " +
                                               trees.config_path + ".bak)");
  }
  EXPECT_EQ(LoadJsonFile(trees.config_path + ".bak"), before);
  Json after = LoadJsonFile(trees.config_path);
  const Json entry = after["plugins"]["opponents_circle"];
  EXPECT_EQ(entry["radius_m"], 6.0004);
  EXPECT_EQ(entry["beta"], 1.0);  // the map's every parameter, as in use
  after["plugins"].erase("opponents_circle");
  EXPECT_EQ(after, before);  // nothing else changed
  HeatWindow again(trees);
  const int i = again.engine().IndexOf("opponents_circle");
  EXPECT_EQ(again.engine().params(i).Get("radius_m"), 6.0004);
}

// A plugin's boolean and integer parameters read as a config has them, in the line and the file
// (a config refuses 1 or 0 for a boolean), and the saved file loads.
TEST(HeatMapTab, SaveParametersWritesBooleansAsTrueOrFalseAndIntegersWhole) {
  TreeCopy trees;
  Json config = LoadJsonFile(trees.config_path);
  config["plugin_paths"] = {test::TestPluginDir("good")};  // disc_map: radius_m, rings, invert
  std::ofstream(trees.config_path) << config.dump(2);
  {
    HeatWindow w(trees);
    w.Tick(50);
    ASSERT_GT(w.OpenWithMap(), 0);
    QSlider* invert = w.ParamSlider("disc_map", "invert");
    ASSERT_NE(invert, nullptr);
    EXPECT_TRUE(w.text("heat-param-config").contains("\"rings\": 2, \"invert\": true}"))
        << w.text("heat-param-config").toStdString();
    invert->setValue(0);
    w.ApplyParams();
    EXPECT_TRUE(w.text("heat-param-config").contains("\"invert\": false}"))
        << w.text("heat-param-config").toStdString();
    EXPECT_TRUE(SaveParams(w).startsWith("saved the parameters of disc_map to "));
  }
  const Json entry = LoadJsonFile(trees.config_path)["plugins"]["disc_map"];
  EXPECT_TRUE(entry["invert"].is_boolean());
  EXPECT_EQ(entry["invert"], false);
  EXPECT_TRUE(entry["rings"].is_number_integer());
  EXPECT_EQ(entry["rings"], 2);
  HeatWindow again(trees);  // the plugin host takes the file's values
  const int i = again.engine().IndexOf("disc_map");
  ASSERT_GE(i, 0);
  EXPECT_EQ(again.engine().params(i).Get("invert"), 0.0);
}

// On the shipped config, Save parameters never writes it: the values go to the user's layer
// over it, and the tab says how to play them.
TEST(HeatMapTab, SaveParametersOfTheShippedConfigGoesToTheUsersLayer) {
  UserFolder user;
  const std::string shipped = std::string(PBS_SOURCE_DIR) + "/config/strategy.json";
  const std::string shipped_text = ReadText(shipped);
  const std::string layer = (user.dir / "pbs/config/strategy.json").string();
  HeatWindow w("");
  w.Tick(50);
  ASSERT_GT(w.OpenWithMap(), 0);
  ASSERT_NE(w.ParamSlider("opponents_circle", "beta"), nullptr);
  EXPECT_TRUE(w.Find<QPushButton>("heat-param-save")
                  ->toolTip()
                  .contains("into " + QString::fromStdString(layer) + " "));
  w.ParamSlider("opponents_circle", "beta")->setValue(1000);  // its maximum, 10
  w.Refresh();
  EXPECT_EQ(SaveParams(w).toStdString(), "saved the parameters of opponents_circle to " + layer +
                                             "; to play them: --config " + layer);
  EXPECT_EQ(ReadText(shipped), shipped_text);
  EXPECT_EQ(LoadJsonFile(layer),
            Json::parse(R"({"plugins": {"opponents_circle": {"radius_m": 3.0, "beta": 10.0}}})"));
  EXPECT_EQ(LoadStrategyConfigOrDefault(layer).OverridesFor("opponents_circle").size(), 2u);
}

// A value the map cannot be precomputed with (faulty_map's mode 4: its stamp is NaN) is refused:
// the tab says why, once, and the trackbar goes back to the value in use, which the engine kept.
TEST(HeatMapTab, ARefusedParameterSaysWhyAndTheTrackbarGoesBack) {
  const std::string config =
      test::WriteFaultyConfig(test::FreshDir("gui-param-refused", "config"), {});
  HeatWindow w(config);
  w.Tick(50);
  ASSERT_GT(w.OpenWithMap(), 0);
  QSlider* mode = w.ParamSlider("faulty_map", "mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->minimum(), 0);  // an integer: whole steps over its range
  EXPECT_EQ(mode->maximum(), 5);
  HeatMapEngine& engine = w.engine();
  const int index = engine.IndexOf("faulty_map");

  mode->setValue(4);
  w.ApplyParams();
  EXPECT_EQ(engine.params(index).Get("mode"), 0);  // the old stamps are still in use
  const QString result = w.text("heat-result");
  EXPECT_TRUE(result.contains("parameter refused: ")) << result.toStdString();
  EXPECT_TRUE(result.contains("faulty_map")) << result.toStdString();
  EXPECT_EQ(result.count("parameter refused: "), 1) << result.toStdString();
  w.Refresh();  // the same refusal is not shown again
  EXPECT_EQ(w.text("heat-result").count("parameter refused: "), 1);
  EXPECT_EQ(mode->value(), 0);
  EXPECT_EQ(w.ParamValue("faulty_map", "mode"), "0");
}

TEST(HeatMapTab, GoalkeeperHasNoMapAndSaysSo) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(250);
  QTest::keyClick(w.window.get(), Qt::Key_F3);
  int keeper = 0;
  for (int id = 1; id <= 5 && !keeper; ++id) {
    w.window->controller().SelectRobot(id);
    w.Refresh();
    if (!w.frame().has_map) keeper = id;
  }
  ASSERT_GT(keeper, 0) << "the goalkeeper has a map";
  EXPECT_TRUE(w.field()->heat_map_image().isNull());  // no stale picture of another robot
  EXPECT_TRUE(w.text("heat-notice").contains("has no heat map"))
      << w.text("heat-notice").toStdString();
  for (const std::string& map : w.frame().tuning.base_maps)
    EXPECT_FALSE(w.slider(map)->isEnabled());
  QApplication::processEvents();
  test::Shot(*w.window, "heat-map-goalkeeper");
}

TEST(HeatMapTab, TrackbarChangesThePixelsWhereItsMapActsOnly) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(250);
  ASSERT_GT(w.OpenWithMap(), 0);
  // The opponents' circles act within radius_m (3 m by default) of each opponent only.
  const std::string map = "opponents_circle";
  const std::string state = StateWithPartialWeight(w.frame(), w, map);
  ASSERT_FALSE(state.empty());
  const double was = WeightOf(w.frame(), map);
  const QImage before = w.field()->heat_map_image().copy();
  ASSERT_FALSE(before.isNull());

  w.slider(map)->setValue(0);  // as a drag does: valueChanged
  w.Refresh();                 // the map in that state, on the same world, with the new tree
  EXPECT_DOUBLE_EQ(WeightOf(w.frame(), map), 0.0);
  EXPECT_EQ(w.text(QString::fromStdString("heat-weight-value-" + map)), "0.00");
  const QImage after = w.field()->heat_map_image().copy();
  ASSERT_EQ(after.size(), before.size());

  const std::vector<sdk::Vec2> opponents = DecisionView(w.frame().decision).opponents();
  ASSERT_FALSE(opponents.empty());
  const sdk::GridSpec& g = w.frame().map.grid;
  const double reach_m = 3.0 + g.cell_m;  // radius plus a cell's rounding
  int changed = 0, far = 0;
  for (int y = 0; y < after.height(); ++y)
    for (int x = 0; x < after.width(); ++x) {
      const int row = g.rows - 1 - y;  // image line 0 is the top of the field
      const sdk::Vec2 p{g.origin_x + (x + 0.5) * g.cell_m, g.origin_y + (row + 0.5) * g.cell_m};
      double nearest = 1e9;
      for (const sdk::Vec2& o : opponents)
        nearest = std::min(nearest, std::hypot(p.x - o.x, p.y - o.y));
      const bool differs = before.pixel(x, y) != after.pixel(x, y);
      if (differs) ++changed;
      if (nearest > reach_m) {
        ++far;
        EXPECT_FALSE(differs) << "cell " << x << "," << row << " is " << nearest
                              << " m from every opponent";
        if (differs) return;  // one is enough to show
      }
    }
  EXPECT_GT(changed, 50);
  EXPECT_GT(far, 1000);  // the check above had cells to look at

  // The running strategy uses it from the next tick, and the tab marks the edit unsaved.
  w.Tick(1);
  EXPECT_DOUBLE_EQ(WeightOf(w.frame(), map), 0.0);
  EXPECT_TRUE(w.frame().tuning.dirty);
  EXPECT_TRUE(w.text("heat-modified").contains("modified"));
  EXPECT_NE(was, 0.0);
}

TEST(HeatMapTab, SaveWritesTheUsersCopyAndANewSourceOnItsConfigReadsItBack) {
  UserFolder user;
  const std::string shipped = std::string(PBS_SOURCE_DIR) + "/trees/player.json";
  const std::string original = ReadText(shipped);
  std::string state;
  const std::string map = "teammates";
  std::string first_save;
  {
    HeatWindow w("");
    w.Tick(100);
    ASSERT_GT(w.OpenWithMap(), 0);
    ASSERT_TRUE(fs::equivalent(w.frame().tuning.path, shipped));
    EXPECT_EQ(w.frame().tuning.save_path, user.player());
    EXPECT_TRUE(w.text("heat-file") == "Save writes " + QString::fromStdString(user.player()))
        << w.text("heat-file").toStdString();
    state = StateWithPartialWeight(w.frame(), w, "distance");
    ASSERT_FALSE(state.empty());
    w.slider(map)->setValue(36);
    w.Refresh();
    EXPECT_TRUE(w.text("heat-modified").contains("modified"));
    EXPECT_FALSE(fs::exists(user.player()));  // nothing written before Save

    QTest::mouseClick(w.Find<QPushButton>("heat-save"), Qt::LeftButton);
    w.Refresh();
    EXPECT_EQ(w.text("heat-result").toStdString(), "saved the weights to " + user.player() +
                                                       "; to play them: --config " + user.config());
    EXPECT_TRUE(w.window->status_line()->text().contains("saved the weights to"));
    EXPECT_EQ(w.text("heat-modified"), "as in the file");
    EXPECT_FALSE(w.frame().tuning.dirty);
    first_save = ReadText(user.player());

    // A second save keeps the first as .bak.
    w.slider(map)->setValue(37);
    w.Refresh();
    QTest::mouseClick(w.Find<QPushButton>("heat-save"), Qt::LeftButton);
    w.Refresh();
    EXPECT_EQ(w.text("heat-result").toStdString(),
              "saved the weights to " + user.player() + " (the old file kept as " + user.player() +
                  ".bak); to play them: --config " + user.config());
  }
  EXPECT_EQ(ReadText(shipped), original);  // the shipped tree is never written
  EXPECT_EQ(ReadText(user.player() + ".bak"), first_save);
  // The file: the same JSON with that one weight changed, formatted with a 2-space indent.
  const std::string saved = ReadText(user.player());
  const Json after = ParseJson(saved, user.player());
  EXPECT_EQ(saved, after.dump(2) + "\n");
  Json expected = ParseJson(original, shipped);
  // Compare structurally: exactly one number differs, at .../weights/teammates, now 0.37.
  std::vector<std::string> diffs;
  std::function<void(const Json&, const Json&, const std::string&)> diff =
      [&](const Json& a, const Json& b, const std::string& at) {
        if (a.type() != b.type() || (!a.is_object() && !a.is_array() && a != b)) {
          diffs.push_back(at);
          return;
        }
        if (a.is_object()) {
          std::vector<std::string> ka, kb;
          for (const auto& [k, v] : a.items()) ka.push_back(k);
          for (const auto& [k, v] : b.items()) kb.push_back(k);
          if (ka != kb) {
            diffs.push_back(at + " (keys)");
            return;
          }
          for (const auto& [k, v] : a.items()) diff(v, b.at(k), at + "/" + k);
        } else if (a.is_array()) {
          if (a.size() != b.size()) {
            diffs.push_back(at + " (size)");
            return;
          }
          for (std::size_t i = 0; i < a.size(); ++i) diff(a[i], b[i], at + "/" + std::to_string(i));
        }
      };
  diff(expected, after, "");
  ASSERT_EQ(diffs.size(), 1u) << (diffs.empty() ? "" : diffs[0]);
  EXPECT_TRUE(diffs[0].ends_with("/weights/" + map)) << diffs[0];
  EXPECT_DOUBLE_EQ(after.at(Json::json_pointer(diffs[0])).get<double>(), 0.37);

  // A new window on the config written beside it (layered over the shipped one) plays it.
  HeatWindow again(user.config());
  again.Tick(20);
  ASSERT_GT(again.OpenWithMap(), 0);
  EXPECT_EQ(again.frame().tuning.path, user.player());
  EXPECT_EQ(again.frame().tuning.save_path, user.player());  // the user's own: saved back to it
  again.ChooseState(state);
  EXPECT_DOUBLE_EQ(WeightOf(again.frame(), map), 0.37);
  EXPECT_EQ(again.slider(map)->value(), 37);
}

// Save As: the button opens a file dialog; the file chosen there is written, the strategy's file
// is not, and the tab says Save writes there from then on.
TEST(HeatMapTab, SaveAsWritesTheFileTheDialogNames) {
  TreeCopy trees;
  const std::string original = ReadText(trees.player);
  HeatWindow w(trees);
  w.Tick(60);
  ASSERT_GT(w.OpenWithMap(), 0);
  EXPECT_EQ(w.text("heat-file").toStdString(), "Save writes " + trees.player);
  EXPECT_EQ(w.Find<QLabel>("heat-file")->toolTip(),
            "The strategy reads this file; Save writes it back.");
  const std::string state = StateWithPartialWeight(w.frame(), w, "distance");
  ASSERT_FALSE(state.empty());
  w.slider("teammates")->setValue(41);
  w.Refresh();
  QTest::mouseClick(w.Find<QPushButton>("heat-save-as"), Qt::LeftButton);
  auto* dialog = w.window->findChild<QFileDialog*>("heat-save-as-dialog");
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_EQ(dialog->acceptMode(), QFileDialog::AcceptSave);
  const std::string target = (test::FreshDir("gui-save-as", "out") / "attack.json").string();
  dialog->selectFile(QString::fromStdString(target));
  static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept, as its Save button does
  w.Refresh();
  EXPECT_EQ(w.text("heat-result").toStdString(),
            "saved the weights to " + target + "; to play them: --config " +
                (fs::path(target).parent_path() / "attack.config.json").string());
  EXPECT_EQ(ReadText(trees.player), original);
  const Json saved = ParseJson(ReadText(target), target);
  EXPECT_DOUBLE_EQ(
      saved.at(Json::json_pointer(LeafPointer(saved, state) + "/weights/teammates")).get<double>(),
      0.41);
  EXPECT_EQ(w.frame().tuning.save_path, target);
  EXPECT_EQ(w.text("heat-file").toStdString(), "Save writes " + target);
  EXPECT_EQ(w.Find<QLabel>("heat-file")->toolTip().toStdString(),
            "The strategy reads " + trees.player + " (never written by Save).");
}

TEST(HeatMapTab, FileEditedOnDiskMovesTheTrackbars) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(100);
  ASSERT_GT(w.OpenWithMap(), 0);
  const std::string map = "distance";
  const std::string state = StateWithPartialWeight(w.frame(), w, map);
  ASSERT_FALSE(state.empty());
  // An unsaved edit, then someone edits the file: theirs wins, and the tab says so.
  w.slider("teammates")->setValue(44);
  w.Refresh();
  ASSERT_TRUE(w.frame().tuning.dirty);
  Json tree = ParseJson(ReadText(trees.player), trees.player);
  // Edit the shown state's leaf: find it as the frame names it (its path of condition names).
  const MapSnapshot& shown = w.frame().map;
  ASSERT_EQ(shown.player_state, state);
  const std::string pointer = LeafPointer(tree, state);
  ASSERT_FALSE(pointer.empty()) << state;
  tree[Json::json_pointer(pointer + "/weights/" + map)] = 0.91;
  trees.Write(tree.dump(2) + "\n");
  w.Tick(25);  // the sources look at the tree files every 25 ticks
  EXPECT_DOUBLE_EQ(WeightOf(w.frame(), map), 0.91);
  EXPECT_EQ(w.slider(map)->value(), 91);
  EXPECT_EQ(w.text(QString::fromStdString("heat-weight-value-" + map)), "0.91");
  EXPECT_FALSE(w.frame().tuning.dirty);
  EXPECT_EQ(w.text("heat-modified"), "as in the file");
  EXPECT_TRUE(w.text("heat-result").contains("changed on disk"))
      << w.text("heat-result").toStdString();
}

TEST(HeatMapTab, CheckboxAndDropdownShowAnotherStatesMap) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(250);
  ASSERT_GT(w.OpenWithMap(), 0);
  const std::string own = w.frame().map.player_state;
  const QImage before = w.field()->heat_map_image().copy();
  // The state whose map differs most from the robot's own.
  std::string other;
  int most = 0;
  for (const std::string& s : std::vector<std::string>(w.frame().tuning.player_states)) {
    if (s == own) continue;
    w.ChooseState(s);
    const QImage& img = w.field()->heat_map_image();
    if (img.size() != before.size()) continue;
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) n += img.pixel(x, y) != before.pixel(x, y);
    if (n > most) {
      most = n;
      other = s;
    }
  }
  ASSERT_FALSE(other.empty());
  w.ChooseState(other);
  EXPECT_EQ(w.frame().map.player_state, other);
  EXPECT_GT(most, before.width() * before.height() / 20);
  EXPECT_TRUE(
      w.text("heat-notice").contains("as if in player state " + QString::fromStdString(other)));
  for (const std::string& map : w.frame().tuning.base_maps)
    EXPECT_EQ(w.slider(map)->value(), std::lround(WeightOf(w.frame(), map) * 100)) << map;
  QApplication::processEvents();
  test::Shot(*w.window, "heat-map-other-state");
  // Unchecked: the robot's own map again.
  w.Find<QCheckBox>("heat-other-state")->setChecked(false);
  w.Refresh();
  EXPECT_EQ(w.frame().tuning.shown_state, w.frame().map.player_state);
}

TEST(HeatMapTab, RefusedWeightEditShowsItsMessage) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(100);
  ASSERT_GT(w.OpenWithMap(), 0);
  // Someone renames the leaf of the shown state on disk (one of a test's cases, whose label
  // may be anything); the worker reloads it before the tab sees a new frame, so the tab's
  // trackbars still belong to the old state when the user moves one.
  Json tree = ParseJson(ReadText(trees.player), trees.player);
  std::string state, pointer;
  for (const std::string& s : w.frame().tuning.player_states) {
    pointer = LeafPointer(tree, s);
    const std::size_t cut = pointer.rfind('/');
    if (cut != std::string::npos && pointer.substr(0, cut).find("/cases/") != std::string::npos &&
        std::isdigit(static_cast<unsigned char>(pointer[cut - 1]))) {
      state = s;
      break;
    }
  }
  ASSERT_FALSE(state.empty());
  w.ChooseState(state);
  const std::size_t cut = pointer.rfind('/');
  Json& parent = tree[Json::json_pointer(pointer.substr(0, cut))];
  const std::string leaf = pointer.substr(cut + 1);
  Json renamed = Json::object();  // the same keys in the same order, the leaf's renamed
  for (auto& [k, v] : parent.items()) renamed[k == leaf ? leaf + "Renamed" : k] = v;
  parent = renamed;
  trees.Write(tree.dump(2) + "\n");
  for (int i = 0; i < 25; ++i) w.runner->Step();  // no Pump: the window has not seen it
  QSlider* s = w.slider("distance");
  ASSERT_TRUE(s->isEnabled());
  s->setValue(s->value() == 50 ? 51 : 50);
  w.Refresh();
  const std::string want = "unknown player state '" + state + "'";
  EXPECT_TRUE(w.window->status_line()->text().contains(QString::fromStdString(want)))
      << w.window->status_line()->text().toStdString();
  EXPECT_TRUE(w.text("heat-result").contains("weight refused: "))
      << w.text("heat-result").toStdString();
  EXPECT_TRUE(w.text("heat-result").contains(QString::fromStdString(want)));
  EXPECT_TRUE(w.text("heat-result").contains("no longer in the tree"));
  // The tab moved on to a state the tree has.
  w.Refresh();
  EXPECT_NE(w.frame().tuning.shown_state, state);
  EXPECT_TRUE(w.frame().has_map);
}

// With the runner's worker ticking (the real window): the edit crosses threads as an action, the
// trackbar does not jump back while frames made before the edit arrive, and the frame brings
// the new weight back.
TEST(HeatMapTab, TrackbarEditsCrossToTheWorkerThread) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(50);
  ASSERT_GT(w.OpenWithMap(), 0);
  const std::string state = StateWithPartialWeight(w.frame(), w, "distance");
  ASSERT_FALSE(state.empty());
  QSlider* s = w.slider("distance");
  const int target = s->value() == 77 ? 78 : 77;
  w.runner->SetSpeed(0);  // as fast as it goes: many frames in flight
  w.runner->Start();
  s->setValue(target);
  bool arrived = false;
  for (int i = 0; i < 200 && !arrived; ++i) {
    QTest::qWait(10);
    w.window->Pump();
    EXPECT_EQ(s->value(), target);  // never back to the old value
    arrived = std::lround(WeightOf(*w.runner->frame(), "distance") * 100) == target;
  }
  w.runner->Stop();
  EXPECT_TRUE(arrived);
  EXPECT_EQ(w.runner->frame()->tuning.shown_state, state);
  EXPECT_TRUE(w.runner->frame()->tuning.dirty);
}

// The station source (--backend udp) fills the same tuning: a chosen state's trackbars edit its
// strategy, and Save writes its tree file back (the user's own copy), keeping the old one as .bak.
TEST(HeatMapTab, StationSourceTunesAndSavesToo) {
  TreeCopy trees;
  test::UdpStationWindow u(2, 1400, 900, trees.config_path);
  Runner& runner = *u.runner;
  MainWindow& window = *u.window;
  for (int i = 0; i < 3; ++i) {
    u.robots.Report(1, -3, 0);
    u.robots.Report(2, -1, 2);
    u.Tick();
  }
  QTest::keyClick(&window, Qt::Key_F3);
  window.controller().SelectRobot(2);
  runner.Refresh();
  window.Pump();
  const Frame::Tuning& t = runner.frame()->tuning;
  ASSERT_TRUE(t.available) << t.error;
  EXPECT_EQ(t.path, trees.player);
  auto* other = window.findChild<QCheckBox*>("heat-other-state");
  auto* box = window.findChild<QComboBox*>("heat-state");
  ASSERT_TRUE(other && box);
  other->setChecked(true);
  box->setCurrentIndex(box->count() - 1);
  runner.Refresh();
  window.Pump();
  const std::string state = runner.frame()->tuning.shown_state;
  ASSERT_EQ(state, box->currentText().toStdString());
  EXPECT_EQ(runner.frame()->tuning.save_path, trees.player);
  const std::string original = ReadText(trees.player);
  auto* s = window.findChild<QSlider*>("heat-weight-zone");
  ASSERT_NE(s, nullptr);
  ASSERT_TRUE(s->isEnabled());
  const int target = s->value() == 12 ? 13 : 12;
  s->setValue(target);
  runner.Refresh();
  window.Pump();
  EXPECT_EQ(std::lround(WeightOf(*runner.frame(), "zone") * 100), target);
  QTest::mouseClick(window.findChild<QPushButton*>("heat-save"), Qt::LeftButton);
  runner.Refresh();
  window.Pump();
  EXPECT_EQ(
      window.findChild<QLabel*>("heat-result")->text().toStdString(),
      "saved the weights to " + trees.player + " (the old file kept as " + trees.player + ".bak)");
  EXPECT_EQ(ReadText(trees.player + ".bak"), original);
  const Json saved = ParseJson(ReadText(trees.player), trees.player);
  EXPECT_DOUBLE_EQ(
      saved.at(Json::json_pointer(LeafPointer(saved, state) + "/weights/zone")).get<double>(),
      target / 100.0);
}

// A tree file broken on disk is refused with its file and place; the trackbars keep the tree
// the strategy still runs.
TEST(HeatMapTab, BrokenFileOnDiskIsRefusedAndTheOldWeightsStay) {
  TreeCopy trees;
  HeatWindow w(trees);
  w.Tick(50);
  ASSERT_GT(w.OpenWithMap(), 0);
  const std::string state = StateWithPartialWeight(w.frame(), w, "distance");
  ASSERT_FALSE(state.empty());
  const int before = w.slider("distance")->value();
  std::string text = ReadText(trees.player);
  {
    std::ofstream good(trees.player + ".good", std::ios::binary);
    good << text;
  }
  text.insert(text.find('{') + 1, "\n  \"condition\" \"our_ball\",");  // no colon
  trees.Write(text);
  w.Tick(25);
  const QString file = w.text("heat-file");
  EXPECT_TRUE(file.startsWith("The edited file is refused")) << file.toStdString();
  EXPECT_TRUE(file.contains(QString::fromStdString(trees.player) + ":2:")) << file.toStdString();
  EXPECT_EQ(w.slider("distance")->value(), before);
  EXPECT_EQ(w.frame().tuning.shown_state, state);
  // On the tab itself, in red: not "as in the file".
  EXPECT_TRUE(w.text("heat-modified").startsWith("● the file on disk is refused"))
      << w.text("heat-modified").toStdString();
  EXPECT_TRUE(w.Find<QLabel>("heat-modified")->styleSheet().contains("#c00000"));
  EXPECT_TRUE(w.Find<QLabel>("heat-file")->styleSheet().contains("#c00000"));

  // A misspelt key parses but is refused the same way, with the key named.
  std::string misspelt = ReadText(trees.player + ".good");
  const std::size_t at = misspelt.find("\"weights\"");
  ASSERT_NE(at, std::string::npos);
  misspelt.replace(at, 9, "\"weigths\"");
  trees.Write(misspelt);
  w.Tick(25);
  EXPECT_TRUE(w.text("heat-file").contains("weigths")) << w.text("heat-file").toStdString();
  EXPECT_TRUE(w.text("heat-modified").startsWith("● the file on disk is refused"));

  // Mended: the tab says so again.
  trees.Write(ReadText(trees.player + ".good"));
  w.Tick(25);
  EXPECT_EQ(w.text("heat-modified"), "as in the file");
  EXPECT_FALSE(w.Find<QLabel>("heat-modified")->styleSheet().contains("#c00000"));
}

}  // namespace
}  // namespace pbs::gui
