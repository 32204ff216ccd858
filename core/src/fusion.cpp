#include "pbs/core/fusion.h"

#include <algorithm>
#include <cmath>

namespace pbs {
namespace {

sdk::Vec2 ToWorld(const sdk::Pose& pose, sdk::Vec2 relative) {
  return pose.position() + sdk::Rotate(relative, pose.theta);
}

// Speeds a finite difference may not exceed: a detection that jumps within the track gate (or a
// ball seen by a new robot) over one short tick would otherwise read as 10-25 m/s. They are the
// bounds of the situation format (world_json.cpp), so every fused world is a valid situation.
constexpr double kMaxOpponentSpeed = 10;  // m/s; MSL robots do 4-5
constexpr double kMaxBallSpeed = 50;      // m/s; a hard kick is 12

sdk::Vec2 ClampSpeed(sdk::Vec2 v, double max) {
  const double n = v.Norm();
  return n > max ? v * (max / n) : v;
}

}  // namespace

void Fusion::Reset() {
  latest_.clear();
  kick_intents_.clear();
  tracks_.clear();
  next_track_id_ = 0;
  have_ball_ = false;
  ball_seen_s_ = -1e9;
  last_update_s_ = -1e9;
  last_holder_id_ = -1;
  fused_ = FusedWorld{};
}

void Fusion::NoteKickCommand(int robot_id, sdk::Vec2 target, bool shot, int receiver_id) {
  kick_intents_[robot_id] = {target, shot, receiver_id};
}

const FusedWorld& Fusion::Update(const std::vector<RobotReport>& reports, double time_s) {
  for (const auto& r : reports) {
    if (!r.has_pose) continue;  // a robot that does not know where it is cannot be placed
    auto it = latest_.find(r.robot_id);
    // Newest wins; the link already drops reordered packets, this keeps fusion safe on its own.
    if (it == latest_.end() || r.time_s >= it->second.time_s) latest_[r.robot_id] = r;
  }
  fused_.dropped_robots.clear();
  for (auto it = latest_.begin(); it != latest_.end();) {
    if (time_s - it->second.time_s > params_.robot_timeout_s) {
      fused_.dropped_robots.push_back(it->first);
      it = latest_.erase(it);
    } else {
      ++it;
    }
  }

  sdk::World& w = fused_.world;
  const sdk::GameState game = w.game;
  w = sdk::World{};
  w.game = game;
  w.time_s = time_s;
  for (const auto& [id, r] : latest_) {
    sdk::TeamRobot robot;
    robot.id = id;
    robot.pose = r.pose;
    robot.pose.theta = sdk::WrapAngle(r.pose.theta);
    robot.goalkeeper = (id == params_.goalkeeper_id);
    robot.holds_ball = r.ball.held;
    w.team.push_back(robot);
  }
  FuseBall(time_s);
  FuseOpponents(time_s);
  last_update_s_ = time_s;
  return fused_;
}

void Fusion::FuseBall(double time_s) {
  fused_.ball_outliers.clear();
  fused_.ball_reporters.clear();

  struct Sample {
    int id;
    sdk::Vec2 p;
    double weight;
  };
  std::vector<Sample> samples;
  int holder = -1;
  for (const auto& [id, r] : latest_) {
    if (r.ball.held) {
      // Lowest id wins a (rare) double claim, so the result does not depend on arrival order.
      if (holder < 0) holder = id;
    }
    if (!r.ball.seen || r.ball.confidence <= 0) continue;
    const double dist = r.ball.relative.Norm();
    const double weight = std::clamp(r.ball.confidence / std::max(dist, 1.0), 0.0, 1.0);
    if (weight <= 0) continue;
    samples.push_back({id, ToWorld(r.pose, r.ball.relative), weight});
  }

  auto average = [](const std::vector<Sample>& s, const std::vector<bool>& keep, double* total) {
    sdk::Vec2 sum;
    double wsum = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!keep[i]) continue;
      sum = sum + s[i].p * s[i].weight;
      wsum += s[i].weight;
    }
    *total = wsum;
    return wsum > 0 ? sum * (1.0 / wsum) : sdk::Vec2{};
  };

  sdk::Ball ball;
  bool seen = false;
  sdk::Vec2 position;
  double total_weight = 0;
  if (holder >= 0) {
    const RobotReport& r = latest_.at(holder);
    position = ToWorld(r.pose, {params_.holder_offset_m, 0});
    seen = true;
    total_weight = 1;
    fused_.ball_reporters.push_back(holder);
    for (const auto& s : samples)
      if (s.id != holder && sdk::Distance(s.p, position) > params_.outlier_m)
        fused_.ball_outliers.push_back(s.id);
  } else if (!samples.empty()) {
    // Consensus first: the detection with the most weight agreeing with it (within outlier_m)
    // anchors the ball; detections that disagree with the anchor are outliers. A plain average
    // first would let one wild detection drag the mean away from all the good ones.
    std::size_t anchor = 0;
    double best_support = -1;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      double support = 0;
      for (const auto& o : samples)
        if (sdk::Distance(samples[i].p, o.p) <= params_.outlier_m) support += o.weight;
      if (support > best_support + 1e-12) {
        best_support = support;
        anchor = i;
      }
    }
    std::vector<bool> keep(samples.size(), false);
    for (std::size_t i = 0; i < samples.size(); ++i)
      keep[i] = sdk::Distance(samples[i].p, samples[anchor].p) <= params_.outlier_m;
    position = average(samples, keep, &total_weight);
    for (std::size_t i = 0; i < samples.size(); ++i)
      (keep[i] ? fused_.ball_reporters : fused_.ball_outliers).push_back(samples[i].id);
    seen = true;
  }

  const double dt = time_s - last_update_s_;
  if (seen) {
    ball.position = position;
    ball.confidence = std::clamp(total_weight, 0.0, 1.0);
    ball.known = true;
    if (have_ball_ && dt > 1e-4 && dt < 0.5) {
      const sdk::Vec2 v = (position - last_ball_position_) * (1.0 / dt);
      const double a = params_.velocity_smoothing;
      ball.velocity = ClampSpeed(v * a + last_ball_velocity_ * (1 - a), kMaxBallSpeed);
    }
    have_ball_ = true;
    ball_seen_s_ = time_s;
  } else if (have_ball_ && time_s - ball_seen_s_ <= params_.ball_memory_s) {
    // Nobody sees it: roll it on, with confidence fading to zero over the memory time.
    ball.position = last_ball_position_ + last_ball_velocity_ * std::max(0.0, dt);
    ball.velocity = last_ball_velocity_;
    ball.known = true;
    ball.confidence = 1.0 - (time_s - ball_seen_s_) / params_.ball_memory_s;
  } else {
    have_ball_ = false;
    ball.known = false;
    ball.confidence = 0;
  }
  if (holder >= 0) {
    ball.owner = sdk::BallOwner::kOurs;
    ball.owner_id = holder;
    ball.velocity = {};
  }
  last_ball_position_ = ball.position;
  last_ball_velocity_ = ball.velocity;
  fused_.ball_prediction = ball.position + ball.velocity * params_.prediction_s;
  fused_.world.ball = ball;

  // Ball history: possession and kicks (a holder that lets a fast ball go has kicked it).
  sdk::BallHistory& h = fused_.history;
  if (holder >= 0) {
    h.last_owned_s = time_s;
    h.last_owner = sdk::BallOwner::kOurs;
  }
  if (holder < 0 && last_holder_id_ >= 0 && ball.known &&
      ball.velocity.Norm() >= params_.kick_speed_m_s) {
    h.last_kick_s = time_s;
    h.kicker = fused_.world.IndexOf(last_holder_id_);
    auto intent = kick_intents_.find(last_holder_id_);
    if (intent != kick_intents_.end()) {
      h.kick_target = intent->second.target;
      h.kick_was_shot = intent->second.shot;
      h.receiver = fused_.world.IndexOf(intent->second.receiver_id);
    } else {
      h.kick_target = ball.position + ball.velocity;
      h.kick_was_shot = false;
      h.receiver = -1;
    }
  }
  last_holder_id_ = holder;
}

void Fusion::FuseOpponents(double time_s) {
  sdk::World& w = fused_.world;
  struct Detection {
    sdk::Vec2 p;
    double confidence;
  };
  std::vector<Detection> detections;
  for (const auto& [id, r] : latest_) {
    for (const auto& o : r.opponents) {
      const sdk::Vec2 p = ToWorld(r.pose, o.relative);
      bool ours = false;
      for (const auto& t : w.team)
        if (sdk::Distance(t.pose.position(), p) < params_.own_robot_radius_m) ours = true;
      if (!ours) detections.push_back({p, std::clamp(o.confidence, 0.01, 1.0)});
    }
  }
  // Greedy clustering in a fixed order (robot id, then report order): deterministic.
  struct Cluster {
    sdk::Vec2 sum;
    double weight = 0;
    sdk::Vec2 centre() const { return sum * (1.0 / weight); }
  };
  std::vector<Cluster> clusters;
  for (const auto& d : detections) {
    Cluster* best = nullptr;
    double best_d = params_.merge_radius_m;
    for (auto& c : clusters) {
      const double dist = sdk::Distance(c.centre(), d.p);
      if (dist <= best_d) {
        best_d = dist;
        best = &c;
      }
    }
    if (!best) {
      clusters.push_back({});
      best = &clusters.back();
    }
    best->sum = best->sum + d.p * d.confidence;
    best->weight += d.confidence;
  }
  // Match clusters to tracks, closest pairs first.
  std::vector<bool> used_track(tracks_.size(), false), used_cluster(clusters.size(), false);
  struct Pair {
    double d;
    std::size_t t, c;
  };
  std::vector<Pair> pairs;
  const double dt = std::max(0.0, time_s - last_update_s_);
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const sdk::Vec2 predicted = tracks_[t].position + tracks_[t].velocity * std::min(dt, 0.2);
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      const double d = sdk::Distance(predicted, clusters[c].centre());
      if (d <= params_.track_gate_m) pairs.push_back({d, t, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : (a.t != b.t ? a.t < b.t : a.c < b.c);
  });
  for (const auto& p : pairs) {
    if (used_track[p.t] || used_cluster[p.c]) continue;
    used_track[p.t] = used_cluster[p.c] = true;
    Track& tr = tracks_[p.t];
    const sdk::Vec2 c = clusters[p.c].centre();
    if (dt > 1e-4 && dt < 0.5) {
      const sdk::Vec2 v = (c - tr.position) * (1.0 / dt);
      tr.velocity = ClampSpeed(
          v * params_.velocity_smoothing + tr.velocity * (1 - params_.velocity_smoothing),
          kMaxOpponentSpeed);
    }
    tr.position = c;
    tr.last_seen_s = time_s;
    tr.confidence = std::min(1.0, clusters[p.c].weight);
  }
  for (std::size_t c = 0; c < clusters.size(); ++c)
    if (!used_cluster[c])
      tracks_.push_back(
          {next_track_id_++, clusters[c].centre(), {}, time_s, std::min(1.0, clusters[c].weight)});
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) {
                                 return time_s - t.last_seen_s > params_.track_timeout_s;
                               }),
                tracks_.end());
  for (const auto& t : tracks_) {
    sdk::Opponent o;
    // An opponent unseen this tick keeps its last position; its confidence fades.
    o.position = t.position;
    o.velocity = t.velocity;
    o.confidence = t.confidence * (1.0 - (time_s - t.last_seen_s) / params_.track_timeout_s);
    w.opponents.push_back(o);
  }
  // An opponent close to a slow, free ball holds it.
  if (w.ball.known && w.ball.owner == sdk::BallOwner::kNone &&
      w.ball.velocity.Norm() < params_.kick_speed_m_s) {
    for (const auto& o : w.opponents)
      if (sdk::Distance(o.position, w.ball.position) < params_.opponent_owner_radius_m) {
        w.ball.owner = sdk::BallOwner::kOpponent;
        fused_.history.last_owned_s = time_s;
        fused_.history.last_owner = sdk::BallOwner::kOpponent;
        break;
      }
  }
}

}  // namespace pbs
