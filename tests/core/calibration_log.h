// A scripted log for the calibration's tests (core and GUI): decision records with the phase, our
// score and the ball's owner, and kick records whose outcomes are known.
#pragma once

#include <string>

#include "pbs/core/json.h"
#include "pbs/core/recorder.h"
#include "test_util.h"

namespace pbs::test {

/// A decision record with what the outcome needs: phase, our score, the ball's owner.
inline std::string Tick(double t, bool playing, int score, const Json& owner) {
  return Json{{"time", t},
              {"phase", playing ? "playing" : "stopped"},
              {"world",
               {{"refbox", {{"score_ours", score}, {"score_theirs", 0}}},
                {"ball", {{"x", 0}, {"y", 0}, {"owner", owner}}}}}}
      .dump();
}

inline std::string KickJson(const char* kind, int kicker, int receiver, double p,
                            const char* formula) {
  Json k{{"kicker", kicker},
         {"kind", kind},
         {"decided_s", 0.0},
         {"formula", formula},
         {"params", {{"deviation_m", 6.0}}},
         {"query", {{"from", {1.0, 2.0}}, {"to", {4.0, 2.0}}, {"opponents", {{2.0, 2.5}}}}},
         {"probability", p}};
  if (receiver > 0) k["receiver"] = receiver;
  return k.dump();
}

/// Six kicks with known outcomes, one that the log's end leaves open, one damaged kick record.
inline std::string ScriptedLog() {
  const std::string path = FreshPath("pbs_calibration", "scripted.pbslog");
  Recorder rec({.path = path}, {});
  double t = 0;
  auto tick = [&](bool playing, int score, const Json& owner) {
    t += 0.025;
    rec.Decision(Tick(t, playing, score, owner), t);
  };
  auto kick = [&](const char* kind, int kicker, int receiver, double p) {
    rec.Kick(kicker, KickJson(kind, kicker, receiver, p, kind[0] == 's' ? "goal_f" : "pass_f"), t);
  };
  tick(true, 0, 2);
  tick(true, 0, nullptr);
  kick("pass", 2, 3, 0.9);  // 1: completed (3 is the next holder)
  tick(true, 0, nullptr);
  tick(true, 0, 3);
  tick(true, 0, nullptr);
  kick("pass", 3, 4, 0.6);  // 2: intercepted
  tick(true, 0, "opponent");
  tick(true, 0, 4);
  tick(true, 0, nullptr);
  kick("pass", 4, 5, 0.5);  // 3: another teammate took it: not completed
  tick(true, 0, 2);
  tick(true, 0, nullptr);
  kick("pass", 2, 5, 0.7);  // 4: out of play before anybody held it
  tick(false, 0, nullptr);
  tick(true, 0, 3);
  tick(true, 0, nullptr);
  kick("shot", 3, 0, 0.3);  // 5: the RefBox gives the goal once play stopped
  tick(true, 0, nullptr);
  tick(false, 0, nullptr);
  tick(false, 1, nullptr);
  tick(true, 1, 5);
  tick(true, 1, nullptr);
  kick("shot", 5, 0, 0.2);  // 6: saved (an opponent holds it)
  tick(true, 1, "opponent");
  rec.Kick(2, "{\"kind\": \"lob\"}", t);  // damaged: dropped and counted
  tick(true, 1, 2);
  tick(true, 1, nullptr);
  kick("shot", 2, 0, 0.4);  // 7: the log ends before anything happens
  tick(true, 1, nullptr);
  return path;
}

/// `passes` passes (every second one completed, the others intercepted) and `shots` saved shots,
/// decided with the formulae `pass_formula` and `goal_formula`, in a fresh log; returns its path.
inline std::string PassesAndShotsLog(const std::string& name, int passes, int shots,
                                     const char* pass_formula, const char* goal_formula) {
  const std::string path = FreshPath("pbs_calibration", name);
  Recorder rec({.path = path}, {});
  double t = 0;
  auto tick = [&](const Json& owner) {
    t += 0.025;
    rec.Decision(Tick(t, true, 0, owner), t);
  };
  for (int i = 0; i < passes; ++i) {
    tick(2);
    tick(nullptr);
    rec.Kick(2, KickJson("pass", 2, 3, 0.2 + 0.6 * (i % 2 == 0), pass_formula), t);
    tick(nullptr);
    tick(i % 2 == 0 ? Json(3) : Json("opponent"));
  }
  for (int i = 0; i < shots; ++i) {
    tick(2);
    tick(nullptr);
    rec.Kick(2, KickJson("shot", 2, 0, 0.3, goal_formula), t);
    tick(nullptr);
    tick("opponent");
  }
  tick(nullptr);
  return path;
}

}  // namespace pbs::test
