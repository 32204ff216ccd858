// The cameras' renderer: per-pixel ray casting against a small scene (floor with the field's
// lines, the arena's boards, the goals, the robots, the ball). Each camera model holds a table
// of its pixels' rays in the robot's frame (built once); a picture is one pass over the pixels
// for the floor and the boards, then, for each object, a pass over the pixels its bounding
// sphere can cover, keeping the nearest hit per pixel. docs/vision.md describes the models.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "pbs/core/error.h"
#include "pbs/sim/camera.h"

namespace pbs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr float kFar = 1e9f;
constexpr double kBoardHeightM = 0.5;  // the arena's boards (the simulator's walls), as drawn
constexpr double kHallRangeM = 40;     // floor farther than this is the hall's, not drawn

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double Dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 Cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double Norm(V3 a) {
  return std::sqrt(Dot(a, a));
}
V3 Unit(V3 a) {
  return (1 / Norm(a)) * a;
}

struct Rgb {
  double r = 0, g = 0, b = 0;
};
Rgb operator*(double s, Rgb c) {
  return {s * c.r, s * c.g, s * c.b};
}

// What a pixel shows, for the line segmentation and the tests.
enum Cls : std::uint8_t { kNothing, kBlind, kHall, kCarpet, kLine, kBoard, kGoal, kRobot, kBall };

const Rgb kCarpetRgb{38, 128, 46};
const Rgb kLineRgb{238, 238, 232};
const Rgb kHallFloorRgb{72, 72, 76};
const Rgb kBoardRgb{46, 56, 98};
const Rgb kBallRgb{255, 122, 0};
const Rgb kPostRgb{246, 246, 246};
const Rgb kNetRgb{192, 192, 198};
const Rgb kBodyRgb{30, 30, 32};
const Rgb kTeamRgb[kTeams] = {{0, 196, 232}, {232, 0, 168}};
constexpr double kMarkerLowM = 0.55, kMarkerHighM = 0.75;  // the team colour band on a robot
// Overlay colours.
const Rgb kBallBox{255, 232, 0};
const Rgb kTeammateBox{0, 222, 255};
const Rgb kOpponentBox{255, 64, 204};
const Rgb kLinePoint{255, 36, 36};

// Light from above, a little from the front left.
const V3 kLight = Unit({0.35, 0.25, 0.9});
double Shade(V3 normal) {
  return 0.7 + 0.3 * std::max(0.0, Dot(normal, kLight));
}

// Fast, seedable noise: splitmix64.
struct Noise {
  explicit Noise(std::uint64_t seed) : s(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0); }
  // Sum of three uniforms (21 bits each, one draw): close enough to a Gaussian for pixel
  // noise, and cheap. Unit standard deviation.
  double Gauss() {
    const std::uint64_t r = Next();
    constexpr double k = 1.0 / 2097152.0;
    return (static_cast<double>(r & 0x1FFFFF) + static_cast<double>((r >> 21) & 0x1FFFFF) +
            static_cast<double>((r >> 42) & 0x1FFFFF)) *
               k * 2.0 -
           3.0;
  }
  std::uint64_t s;
};

// --- the field's lines, rasterised once at 1 cm -----------------------------------------

class FieldTexture {
 public:
  explicit FieldTexture(const SimConfig& c) {
    const sdk::Field& f = c.field;
    hx_ = f.half_length() + f.border_m;
    hy_ = f.half_width() + f.border_m;
    nx_ = static_cast<int>(std::ceil(2 * hx_ / kCell));
    ny_ = static_cast<int>(std::ceil(2 * hy_ / kCell));
    // One bit a cell (480 kB for the MSL field): a picture's floor lookups stay in the cache.
    line_.assign((static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 63) / 64, 0);
    const double hl = f.half_length(), hw = f.half_width(), w = f.line_width_m / 2;
    auto segment = [&](double x0, double y0, double x1, double y1) {
      Stamp(std::min(x0, x1) - w, std::max(x0, x1) + w, std::min(y0, y1) - w, std::max(y0, y1) + w,
            [=](double x, double y) {
              const double dx = x1 - x0, dy = y1 - y0;
              const double l2 = dx * dx + dy * dy;
              const double t =
                  l2 > 0 ? std::clamp(((x - x0) * dx + (y - y0) * dy) / l2, 0.0, 1.0) : 0.0;
              return std::hypot(x - (x0 + t * dx), y - (y0 + t * dy)) <= w;
            });
    };
    auto circle = [&](double cx, double cy, double r, bool inside_field_only) {
      Stamp(cx - r - w, cx + r + w, cy - r - w, cy + r + w, [=](double x, double y) {
        if (inside_field_only && !(std::abs(x) <= hl && std::abs(y) <= hw)) return false;
        return std::abs(std::hypot(x - cx, y - cy) - r) <= w;
      });
    };
    auto disc = [&](double cx, double cy, double r) {
      Stamp(cx - r, cx + r, cy - r, cy + r,
            [=](double x, double y) { return std::hypot(x - cx, y - cy) <= r; });
    };
    segment(-hl, -hw, hl, -hw);
    segment(-hl, hw, hl, hw);
    segment(-hl, -hw, -hl, hw);
    segment(hl, -hw, hl, hw);
    segment(0, -hw, 0, hw);
    circle(0, 0, f.centre_circle_radius_m, false);
    disc(0, 0, 0.1);
    for (const double s : {-1.0, 1.0}) {
      const double gx = s * hl;
      for (const auto& [depth, width] : {std::pair{f.penalty_area_length_m, f.penalty_area_width_m},
                                         std::pair{f.goal_area_length_m, f.goal_area_width_m}}) {
        const double ix = gx - s * depth, hwid = width / 2;
        segment(gx, -hwid, ix, -hwid);
        segment(gx, hwid, ix, hwid);
        segment(ix, -hwid, ix, hwid);
      }
      disc(gx - s * f.penalty_mark_distance_m, 0, 0.1);
      for (const double t : {-1.0, 1.0}) circle(gx, t * hw, 0.75, true);  // corner arcs
    }
  }

  // 0 carpet, 1 line, 2 outside the boards.
  int At(double x, double y) const {
    const int ix = static_cast<int>((x + hx_) * (1 / kCell));
    const int iy = static_cast<int>((y + hy_) * (1 / kCell));
    if (x < -hx_ || y < -hy_ || ix >= nx_ || iy >= ny_) return 2;
    const std::size_t bit =
        static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
    return static_cast<int>((line_[bit >> 6] >> (bit & 63)) & 1);
  }
  double half_x() const { return hx_; }
  double half_y() const { return hy_; }

 private:
  static constexpr double kCell = 0.01;
  template <class F>
  void Stamp(double x0, double x1, double y0, double y1, F on_line) {
    const int i0 = std::max(0, static_cast<int>((x0 + hx_) / kCell));
    const int i1 = std::min(nx_ - 1, static_cast<int>((x1 + hx_) / kCell));
    const int j0 = std::max(0, static_cast<int>((y0 + hy_) / kCell));
    const int j1 = std::min(ny_ - 1, static_cast<int>((y1 + hy_) / kCell));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (on_line((i + 0.5) * kCell - hx_, (j + 0.5) * kCell - hy_)) {
          const std::size_t bit = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                                  static_cast<std::size_t>(i);
          line_[bit >> 6] |= std::uint64_t{1} << (bit & 63);
        }
  }
  double hx_ = 0, hy_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint64_t> line_;
};

// --- camera models --------------------------------------------------------------------

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

class Model {
 public:
  virtual ~Model() = default;
  int width = 0, height = 0;
  V3 eye;                          // the viewpoint, robot frame, z above the floor
  std::vector<float> dirs;         // 3 per pixel: the ray, robot frame, unit
  std::vector<std::uint8_t> mask;  // 0 no ray (outside the mirror), 1 blind centre, 2 a ray
  std::vector<float> gain;         // brightness per pixel (empty: 1)
  // A point relative to the eye (robot frame) to pixel coordinates; false when not seen.
  virtual bool Project(V3 rel, double& u, double& v) const = 0;
  // Pixels a sphere (centre relative to the eye, robot frame) can cover.
  virtual PixelBox SphereBox(V3 rel, double radius) const = 0;

 protected:
  PixelBox Clamp(double u0, double v0, double u1, double v1) const {
    PixelBox b;
    b.x0 = std::max(0, static_cast<int>(std::floor(u0)) - 1);
    b.y0 = std::max(0, static_cast<int>(std::floor(v0)) - 1);
    b.x1 = std::min(width - 1, static_cast<int>(std::ceil(u1)) + 1);
    b.y1 = std::min(height - 1, static_cast<int>(std::ceil(v1)) + 1);
    return b;
  }
  PixelBox Full() const { return {0, 0, width - 1, height - 1}; }
};

class OmniModel final : public Model {
 public:
  explicit OmniModel(const OmniCameraConfig& c)
      : rim_(c.rim_angle_deg * kDeg), profile_(c.profile), blind_(c.blind_radius) {
    if (c.size_px < 16 || c.size_px > 4096)
      throw Error("omni camera: size_px " + std::to_string(c.size_px) + ": expected 16..4096");
    if (!(c.rim_angle_deg > 0 && c.rim_angle_deg < 180))
      throw Error("omni camera: rim_angle_deg: expected 0 < angle < 180");
    if (!(c.profile >= 1 && c.profile <= 5)) throw Error("omni camera: profile: expected 1..5");
    if (!(c.blind_radius >= 0 && c.blind_radius < 1))
      throw Error("omni camera: blind_radius: expected 0 <= fraction < 1");
    width = height = c.size_px;
    eye = {0, 0, c.mirror_height_m};
    centre_ = c.size_px / 2.0;
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    dirs.assign(3 * n, 0.f);
    mask.assign(n, 0);
    gain.assign(n, 1.f);
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const double du = u + 0.5 - centre_, dv = v + 0.5 - centre_;
        const double rr = std::hypot(du, dv) / centre_;
        const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(u);
        if (rr > 1) continue;
        if (rr < blind_) {
          mask[i] = 1;
          continue;
        }
        const double theta = ThetaAt(rr * centre_);
        const double phi = std::atan2(-du, -dv);
        gain[i] = static_cast<float>(1 - 0.25 * rr * rr);  // the mirror darkens towards its rim
        dirs[3 * i] = static_cast<float>(std::sin(theta) * std::cos(phi));
        dirs[3 * i + 1] = static_cast<float>(std::sin(theta) * std::sin(phi));
        dirs[3 * i + 2] = static_cast<float>(-std::cos(theta));
        mask[i] = 2;
      }
  }

  // The mirror's profile: a ray's angle from straight down to its radius in pixels and back.
  double RadiusAt(double theta) const {
    return centre_ * std::pow(std::max(0.0, theta) / rim_, profile_);
  }
  double ThetaAt(double radius_px) const {
    return rim_ * std::pow(std::max(0.0, radius_px) / centre_, 1 / profile_);
  }
  double centre() const { return centre_; }
  double blind_radius_px() const { return blind_ * centre_; }

  bool Project(V3 rel, double& u, double& v) const override {
    const double theta = std::atan2(std::hypot(rel.x, rel.y), -rel.z);
    if (theta > rim_) return false;
    const double phi = std::atan2(rel.y, rel.x);
    const double r = RadiusAt(theta);
    u = centre_ - r * std::sin(phi);
    v = centre_ - r * std::cos(phi);
    return true;
  }

  PixelBox SphereBox(V3 rel, double radius) const override {
    const double d = Norm(rel);
    if (d <= radius) return Full();
    const double alpha = std::asin(radius / d);
    const double theta = std::atan2(std::hypot(rel.x, rel.y), -rel.z);
    const double lo = theta - alpha, hi = std::min(theta + alpha, rim_);
    if (lo > rim_) return {};
    const double r_hi = RadiusAt(hi);
    if (lo <= 0 || std::sin(alpha) >= std::sin(theta))
      return Clamp(centre_ - r_hi, centre_ - r_hi, centre_ + r_hi, centre_ + r_hi);
    const double beta = std::asin(std::min(1.0, std::sin(alpha) / std::sin(theta)));
    const double phi = std::atan2(rel.y, rel.x);
    const double r_lo = RadiusAt(lo);
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    auto add = [&](double r, double a) {
      const double u = centre_ - r * std::sin(a), v = centre_ - r * std::cos(a);
      u0 = std::min(u0, u);
      u1 = std::max(u1, u);
      v0 = std::min(v0, v);
      v1 = std::max(v1, v);
    };
    for (const double r : {r_lo, r_hi})
      for (const double a : {phi - beta, phi + beta}) add(r, a);
    for (int k = -2; k <= 2; ++k) {  // the sector's outer arc may bulge past its corners
      const double delta = std::remainder(k * kPi / 2 - phi, 2 * kPi);
      if (std::abs(delta) <= beta) add(r_hi, phi + delta);
    }
    return Clamp(u0, v0, u1, v1);
  }

 private:
  double rim_, profile_, blind_, centre_ = 0;
};

class PinholeModel final : public Model {
 public:
  explicit PinholeModel(const DepthCameraConfig& c) {
    if (c.width_px < 16 || c.height_px < 16 || c.width_px > 4096 || c.height_px > 4096)
      throw Error("front camera: expected 16..4096 pixels a side");
    if (!(c.horizontal_fov_deg > 1 && c.horizontal_fov_deg < 170 && c.vertical_fov_deg > 1 &&
          c.vertical_fov_deg < 170))
      throw Error("front camera: expected fields of view between 1 and 170 degrees");
    width = c.width_px;
    height = c.height_px;
    eye = {c.forward_m, 0, c.height_m};
    const double p = c.pitch_deg * kDeg;
    forward = {std::cos(p), 0, -std::sin(p)};
    right_ = {0, -1, 0};
    down_ = Cross(forward, right_);
    cx_ = width / 2.0;
    cy_ = height / 2.0;
    fx_ = cx_ / std::tan(c.horizontal_fov_deg * kDeg / 2);
    fy_ = cy_ / std::tan(c.vertical_fov_deg * kDeg / 2);
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    dirs.assign(3 * n, 0.f);
    mask.assign(n, 2);
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const V3 d =
            Unit(forward + ((u + 0.5 - cx_) / fx_) * right_ + ((v + 0.5 - cy_) / fy_) * down_);
        const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(u);
        dirs[3 * i] = static_cast<float>(d.x);
        dirs[3 * i + 1] = static_cast<float>(d.y);
        dirs[3 * i + 2] = static_cast<float>(d.z);
      }
  }

  bool Project(V3 rel, double& u, double& v) const override {
    const double z = Dot(rel, forward);
    if (z < 0.01) return false;
    u = cx_ + fx_ * Dot(rel, right_) / z;
    v = cy_ + fy_ * Dot(rel, down_) / z;
    return u >= 0 && v >= 0 && u <= width && v <= height;
  }

  PixelBox SphereBox(V3 rel, double radius) const override {
    const double z = Dot(rel, forward), x = Dot(rel, right_), y = Dot(rel, down_);
    if (z + radius <= 0.01) return {};
    if (z - radius <= 0.01) return Full();
    // Every point of the sphere lies in the box x +- r, y +- r, z +- r, where x / z and y / z
    // are extreme at the box's corners.
    const double zs[2] = {z - radius, z + radius};
    double a0 = 1e9, a1 = -1e9, b0 = 1e9, b1 = -1e9;
    for (const double zz : zs)
      for (const double s : {-1.0, 1.0}) {
        a0 = std::min(a0, (x + s * radius) / zz);
        a1 = std::max(a1, (x + s * radius) / zz);
        b0 = std::min(b0, (y + s * radius) / zz);
        b1 = std::max(b1, (y + s * radius) / zz);
      }
    const double u0 = cx_ + fx_ * a0, u1 = cx_ + fx_ * a1;
    const double v0 = cy_ + fy_ * b0, v1 = cy_ + fy_ * b1;
    if (u1 < 0 || v1 < 0 || u0 > width || v0 > height) return {};
    return Clamp(u0, v0, u1, v1);
  }

  V3 forward;

 private:
  V3 right_, down_;
  double cx_ = 0, cy_ = 0, fx_ = 0, fy_ = 0;
};

// --- the scene ---------------------------------------------------------------------------

// Ray e + t d (t > 0) against the intersection of the slabs lo[k] <= n[k] . p <= hi[k]: the
// entry distance and the entered face's outward normal; false when it misses or the eye is
// inside.
template <int N>
bool HitSlabs(V3 e, V3 d, const V3 (&n)[N], const double (&lo)[N], const double (&hi)[N], double& t,
              V3& normal) {
  double t0 = 1e-6, t1 = 1e30;
  int enter = -1;
  double enter_sign = 0;
  for (int k = 0; k < N; ++k) {
    const double dn = Dot(d, n[k]), en = Dot(e, n[k]);
    if (std::abs(dn) < 1e-12) {
      if (en < lo[k] || en > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - en) / dn, c = (hi[k] - en) / dn;
    double sign = -1;
    if (a > c) {
      std::swap(a, c);
      sign = 1;
    }
    if (a > t0) {
      t0 = a;
      enter = k;
      enter_sign = sign;
    }
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  if (enter < 0) return false;
  t = t0;
  normal = enter_sign * n[enter];
  return true;
}

struct Box3 {
  V3 lo, hi;
  Rgb colour;
};

// Ray against an axis-aligned box: three slabs across the axes.
bool HitBox(V3 e, V3 d, const Box3& b, double& t, V3& normal) {
  static constexpr V3 kAxes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  return HitSlabs(e, d, kAxes, lo, hi, t, normal);
}

// A robot as the rays see it: a hexagonal prism (a flat face at the front), the intersection
// of three slabs across its faces and one across its height; the slabs' normals are worked out
// once per picture, not per ray.
struct Robot {
  Robot(V3 c, double heading, int t, double apothem, double height) : centre(c), team(t) {
    for (int k = 0; k < 3; ++k) {
      const double a = heading + k * kPi / 3;
      normal[k] = {std::cos(a), std::sin(a), 0};
      const double mid = Dot(normal[k], c);
      lo[k] = mid - apothem;
      hi[k] = mid + apothem;
    }
    normal[3] = {0, 0, 1};
    lo[3] = 0;
    hi[3] = height;
  }
  V3 centre;  // on the floor
  int team = 0;
  V3 normal[4];
  double lo[4], hi[4];
};

bool HitRobot(V3 e, V3 d, const Robot& r, double& t, V3& normal) {
  return HitSlabs(e, d, r.normal, r.lo, r.hi, t, normal);
}

bool HitSphere(V3 e, V3 d, V3 c, double radius, double& t) {
  const V3 oc = e - c;
  const double b = Dot(oc, d), cc = Dot(oc, oc) - radius * radius;
  const double disc = b * b - cc;
  if (disc < 0) return false;
  t = -b - std::sqrt(disc);
  return t > 1e-6;
}

struct Scene {
  std::vector<Robot> robots;
  bool ball = true;
  V3 ball_centre;
  std::vector<Box3> goal_boxes[2];
  V3 goal_centre[2];
  double goal_radius = 0;
};

// A picture being made: colour, distance along the ray and class per pixel.
struct Canvas {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> t;
  std::vector<std::uint8_t> cls;
  void Reset(int w, int h) {
    width = w;
    height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    rgb.assign(3 * n, 0);
    t.assign(n, kFar);
    cls.assign(n, kNothing);
  }
  void Set(std::size_t i, Rgb c, float dist, Cls k) {
    rgb[3 * i] = static_cast<std::uint8_t>(std::clamp(c.r, 0.0, 255.0));
    rgb[3 * i + 1] = static_cast<std::uint8_t>(std::clamp(c.g, 0.0, 255.0));
    rgb[3 * i + 2] = static_cast<std::uint8_t>(std::clamp(c.b, 0.0, 255.0));
    t[i] = dist;
    cls[i] = k;
  }
};

// --- overlay drawing (into an RGB8 image) ------------------------------------------------

void FillRect(vision::Image& img, int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(img.width - 1, x1);
  y1 = std::min(img.height - 1, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      std::uint8_t* p = img.pixels.data() + 3 * (static_cast<std::size_t>(y) * img.width + x);
      p[0] = static_cast<std::uint8_t>(c.r);
      p[1] = static_cast<std::uint8_t>(c.g);
      p[2] = static_cast<std::uint8_t>(c.b);
    }
}

void DrawBox(vision::Image& img, const vision::Detection& d, Rgb c) {
  const int x0 = static_cast<int>(std::lround(d.x_px)), y0 = static_cast<int>(std::lround(d.y_px));
  const int x1 = static_cast<int>(std::lround(d.x_px + d.width_px)) - 1;
  const int y1 = static_cast<int>(std::lround(d.y_px + d.height_px)) - 1;
  FillRect(img, x0, y0, x1, y0 + 1, c);
  FillRect(img, x0, y1 - 1, x1, y1, c);
  FillRect(img, x0, y0, x0 + 1, y1, c);
  FillRect(img, x1 - 1, y0, x1, y1, c);
  // The confidence as a bar under the box (above it at the picture's bottom edge).
  const int w = std::max(16, x1 - x0 + 1);
  const int by = y1 + 7 < img.height ? y1 + 3 : y0 - 7;
  FillRect(img, x0, by, x0 + w - 1, by + 3, {40, 40, 40});
  FillRect(img, x0, by,
           x0 + static_cast<int>(std::lround(w * std::clamp(d.confidence, 0.0, 1.0))) - 1, by + 3,
           c);
}

}  // namespace

struct CameraRenderer::Impl {
  Impl(const SimConfig& w, const CameraConfig& c)
      : world(w), config(c), texture(w), omni(c.omni), front(c.front) {
    if (!(c.max_rate_hz > 0)) throw Error("cameras: max_rate_hz must be > 0");
    if (c.pixel_noise < 0) throw Error("cameras: pixel_noise must be >= 0");
    apothem = w.robot_radius_m * std::cos(kPi / 6);
  }

  Scene MakeScene(const CameraMoment& m, int team, int id) const {
    Scene s;
    for (int t = 0; t < kTeams; ++t)
      for (int i = 1; i <= kRobotsPerTeam; ++i) {
        if (t == team && i == id) continue;  // its own body is the blind centre / behind the lens
        const SimRobotState& r = m.state.robot(t, i);
        s.robots.emplace_back(V3{r.pose.x, r.pose.y, 0}, r.pose.theta, t, apothem,
                              world.robot_height_m);
      }
    const Vec3& b = m.state.ball.position;
    s.ball_centre = {b.x, b.y, b.z};
    const double hl = world.field.half_length(), gw = world.field.goal_width_m / 2;
    const double gd = world.field.goal_depth_m, gh = world.goal_height_m;
    const double pw = world.post_width_m, nt = world.net_thickness_m;
    for (int g = 0; g < 2; ++g) {
      const double sx = g == 0 ? -1 : 1;
      auto box = [&](double x0, double x1, double y0, double y1, double z0, double z1, Rgb c) {
        const double a = sx * x0, bx = sx * x1;
        s.goal_boxes[g].push_back({{std::min(a, bx), y0, z0}, {std::max(a, bx), y1, z1}, c});
      };
      box(hl, hl + pw, gw, gw + pw, 0, gh + pw, kPostRgb);
      box(hl, hl + pw, -gw - pw, -gw, 0, gh + pw, kPostRgb);
      box(hl, hl + pw, -gw, gw, gh, gh + pw, kPostRgb);
      box(hl + gd, hl + gd + nt, -gw - pw, gw + pw, 0, gh + pw, kNetRgb);
      box(hl + pw, hl + gd, gw, gw + nt, 0, gh + pw, kNetRgb);
      box(hl + pw, hl + gd, -gw - nt, -gw, 0, gh + pw, kNetRgb);
      box(hl + pw, hl + gd, -gw, gw, gh + pw, gh + pw + nt, kNetRgb);
      s.goal_centre[g] = {sx * (hl + (gd + nt) / 2), 0, (gh + pw + nt) / 2};
    }
    s.goal_radius = std::sqrt(std::pow((gd + nt) / 2, 2) + std::pow(gw + pw + nt, 2) +
                              std::pow((gh + pw + nt) / 2, 2));
    return s;
  }

  // The floor, its lines and the boards for every pixel; then each object over the pixels it
  // can cover.
  void Cast(const Model& model, const sdk::Pose& pose, const Scene& scene, Canvas& canvas) const {
    canvas.Reset(model.width, model.height);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    const V3 eye{pose.x + c * model.eye.x - s * model.eye.y,
                 pose.y + s * model.eye.x + c * model.eye.y, model.eye.z};
    const double wx = texture.half_x(), wy = texture.half_y();
    const std::size_t n = canvas.t.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (model.mask[i] != 2) {
        canvas.cls[i] = model.mask[i] == 1 ? kBlind : kNothing;
        continue;
      }
      const double dx = model.dirs[3 * i], dy = model.dirs[3 * i + 1], dz = model.dirs[3 * i + 2];
      const double wdx = c * dx - s * dy, wdy = s * dx + c * dy;
      double t = kFar;
      Cls k = kHall;
      Rgb colour;
      if (dz < 0) {
        t = eye.z / -dz;
        const double gx = eye.x + t * wdx, gy = eye.y + t * wdy;
        const int cell = t > kHallRangeM ? 2 : texture.At(gx, gy);
        k = cell == 0 ? kCarpet : cell == 1 ? kLine : kHall;
        colour = cell == 0 ? kCarpetRgb : cell == 1 ? kLineRgb : kHallFloorRgb;
      }
      // The boards: the rays that leave the arena meet them first if low enough.
      const double tx = wdx > 0 ? (wx - eye.x) / wdx : wdx < 0 ? (-wx - eye.x) / wdx : kFar;
      const double ty = wdy > 0 ? (wy - eye.y) / wdy : wdy < 0 ? (-wy - eye.y) / wdy : kFar;
      const double tb = std::min(tx, ty);
      if (tb < t && tb > 0) {
        const double z = eye.z + tb * dz;
        if (z >= 0 && z <= kBoardHeightM) {
          t = tb;
          k = kBoard;
          colour = (tx < ty ? 0.8 : 1.0) * kBoardRgb;
        }
      }
      if (k == kHall && dz >= 0) {
        const double up = std::min(1.0, dz * 3);
        colour = {120 + 50 * up, 120 + 50 * up, 126 + 50 * up};
        t = kFar;
      }
      canvas.Set(i, colour, static_cast<float>(t), k);
    }
    auto over = [&](V3 centre, double radius, auto hit) {
      const V3 rel_w = centre - eye;
      const V3 rel{c * rel_w.x + s * rel_w.y, -s * rel_w.x + c * rel_w.y, rel_w.z};
      const PixelBox b = model.SphereBox(rel, radius);
      if (b.empty()) return;
      for (int v = b.y0; v <= b.y1; ++v)
        for (int u = b.x0; u <= b.x1; ++u) {
          const std::size_t i =
              static_cast<std::size_t>(v) * static_cast<std::size_t>(model.width) +
              static_cast<std::size_t>(u);
          if (model.mask[i] != 2) continue;
          const double dx = model.dirs[3 * i], dy = model.dirs[3 * i + 1];
          const V3 d{c * dx - s * dy, s * dx + c * dy, model.dirs[3 * i + 2]};
          hit(i, d);
        }
    };
    const double r_bound = std::hypot(world.robot_radius_m, world.robot_height_m / 2);
    for (const Robot& r : scene.robots)
      over(r.centre + V3{0, 0, world.robot_height_m / 2}, r_bound, [&](std::size_t i, V3 d) {
        double t;
        V3 normal;
        if (!HitRobot(eye, d, r, t, normal) || t >= canvas.t[i]) return;
        const double z = eye.z + t * d.z;
        const Rgb base = z >= kMarkerLowM && z <= kMarkerHighM
                             ? kTeamRgb[static_cast<std::size_t>(r.team)]
                             : kBodyRgb;
        canvas.Set(i, Shade(normal) * base, static_cast<float>(t), kRobot);
      });
    for (int g = 0; g < 2; ++g)
      over(scene.goal_centre[g], scene.goal_radius, [&](std::size_t i, V3 d) {
        for (const Box3& b : scene.goal_boxes[g]) {
          double t;
          V3 normal;
          if (HitBox(eye, d, b, t, normal) && t < canvas.t[i])
            canvas.Set(i, Shade(normal) * b.colour, static_cast<float>(t), kGoal);
        }
      });
    const double br = world.ball_radius_m;
    over(scene.ball_centre, br, [&](std::size_t i, V3 d) {
      double t;
      if (!HitSphere(eye, d, scene.ball_centre, br, t) || t >= canvas.t[i]) return;
      const V3 p = eye + t * d;
      canvas.Set(i, Shade((1 / br) * (p - scene.ball_centre)) * kBallRgb, static_cast<float>(t),
                 kBall);
    });
  }

  // The robot's own detections, as boxes in `model`'s picture.
  void Detections(const Model& model, const Detection& seen,
                  std::vector<vision::Detection>& out) const {
    auto box_of = [&](std::initializer_list<V3> points, vision::Detection& d) {
      double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
      for (const V3& p : points) {
        double u, v;
        if (!model.Project(p - model.eye, u, v)) return false;
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
      u0 = std::max(0.0, u0);
      v0 = std::max(0.0, v0);
      u1 = std::min<double>(model.width, u1);
      v1 = std::min<double>(model.height, v1);
      if (u1 - u0 < 1 || v1 - v0 < 1) return false;
      d.x_px = u0;
      d.y_px = v0;
      d.width_px = u1 - u0;
      d.height_px = v1 - v0;
      return true;
    };
    if (seen.ball_seen) {
      vision::Detection d;
      d.kind = vision::DetectionKind::kBall;
      d.confidence = seen.ball_confidence;
      d.has_position = true;
      d.x_m = seen.ball_relative.x;
      d.y_m = seen.ball_relative.y;
      const double r = world.ball_radius_m;
      const double x = d.x_m, y = d.y_m;
      if (box_of({{x - r, y, r},
                  {x + r, y, r},
                  {x, y - r, r},
                  {x, y + r, r},
                  {x, y, 0},
                  {x, y, 2 * r}},
                 d))
        out.push_back(d);
    }
    auto robots = [&](const std::vector<SeenRobot>& list, vision::DetectionKind kind) {
      const double r = world.robot_radius_m, h = world.robot_height_m;
      for (const SeenRobot& sr : list) {
        vision::Detection d;
        d.kind = kind;
        d.confidence = sr.confidence;
        d.has_position = true;
        d.x_m = sr.relative.x;
        d.y_m = sr.relative.y;
        const double x = d.x_m, y = d.y_m;
        if (box_of({{x - r, y, 0},
                    {x + r, y, 0},
                    {x, y - r, 0},
                    {x, y + r, 0},
                    {x - r, y, h},
                    {x + r, y, h},
                    {x, y - r, h},
                    {x, y + r, h}},
                   d))
          out.push_back(d);
      }
    };
    robots(seen.teammates, vision::DetectionKind::kTeammate);
    robots(seen.opponents, vision::DetectionKind::kOpponent);
  }

  // White-line points found along radial scans of the omni picture's classes.
  void LinePoints(const Canvas& canvas, Noise& noise, std::vector<vision::Detection>& out) const {
    const double centre = omni.centre(), h = config.omni.mirror_height_m;
    const double r_min = omni.blind_radius_px() + 1;
    const double r_max = omni.RadiusAt(std::atan2(config.line_range_m, h));
    for (int k = 0; k < config.line_scan_rays; ++k) {
      const double phi = 2 * kPi * k / config.line_scan_rays;
      const double sp = std::sin(phi), cp = std::cos(phi);
      double run_start = -1;
      for (double r = r_min; r <= r_max + 1; r += 1) {
        const int u = static_cast<int>(centre - r * sp), v = static_cast<int>(centre - r * cp);
        const bool on = r <= r_max && u >= 0 && v >= 0 && u < canvas.width && v < canvas.height &&
                        canvas.cls[static_cast<std::size_t>(v) * canvas.width + u] == kLine;
        if (on && run_start < 0) run_start = r;
        if (on || run_start < 0) continue;
        const double rc = (run_start + r - 1) / 2;
        run_start = -1;
        const double dist = h * std::tan(omni.ThetaAt(rc));
        if (config.noise && noise.Uniform() < config.line_miss_probability) continue;
        const double sigma = config.noise ? 0.02 + 0.01 * dist : 0;
        vision::Detection d;
        d.kind = vision::DetectionKind::kLine;
        d.has_position = true;
        d.x_m = dist * cp + sigma * noise.Gauss();
        d.y_m = dist * sp + sigma * noise.Gauss();
        d.confidence = (1 - 0.5 * dist / config.line_range_m) *
                       (config.noise ? 0.85 + 0.15 * noise.Uniform() : 1.0);
        d.x_px = centre - rc * sp - 2;
        d.y_px = centre - rc * cp - 2;
        d.width_px = d.height_px = 4;
        out.push_back(d);
      }
    }
  }

  void Render(const CameraMoment& m, const vision::CaptureRequest& request,
              vision::Capture& out) const {
    const int id = request.robot_id;
    if (id < 1 || id > kRobotsPerTeam)
      throw Error("cameras: no robot " + std::to_string(id) + " (1..5)");
    bool detections = false, lines = false;
    for (const std::string& o : request.overlays) {
      if (o == kDetectionsOverlay)
        detections = true;
      else if (o == kLinesOverlay)
        lines = true;
      else
        throw Error("cameras: no overlay '" + o + "'");
    }
    const std::string& cam = request.camera;
    const bool is_omni = cam == kOmniCamera, is_lines = cam == kLinesCamera;
    const bool is_rgb = cam == kFrontRgbCamera, is_depth = cam == kFrontDepthCamera;
    if (!is_omni && !is_lines && !is_rgb && !is_depth)
      throw Error("cameras: no camera '" + cam + "'");
    if ((lines && !is_omni) || (detections && !(is_omni || is_rgb)))
      throw Error("cameras: camera '" + cam + "' does not draw that overlay");

    const SimRobotState& robot = m.state.robot(m.team, id);
    const Scene scene = MakeScene(m, m.team, id);
    const Model& model = is_omni || is_lines ? static_cast<const Model&>(omni) : front;
    thread_local Canvas canvas;
    Cast(model, robot.pose, scene, canvas);
    Noise noise(m.serial * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(id) * 977 +
                static_cast<std::uint64_t>(is_omni + 2 * is_lines + 4 * is_rgb + 8 * is_depth));
    out.moment = m.serial;
    out.capture_unix_s = m.wall_unix_s;
    out.robot_time_s = m.state.time_s;
    out.detections.clear();
    const Detection& seen = m.seen[static_cast<std::size_t>(id - 1)];
    const std::size_t n = canvas.t.size();
    const double sigma = config.noise ? config.pixel_noise : 0;

    if (is_depth) {
      out.image = vision::Image::Blank(model.width, model.height, vision::PixelFormat::kDepth16);
      const DepthCameraConfig& dc = config.front;
      for (std::size_t i = 0; i < n; ++i) {
        if (canvas.t[i] >= kFar) continue;
        const double along = canvas.t[i] * (model.dirs[3 * i] * front.forward.x +
                                            model.dirs[3 * i + 1] * front.forward.y +
                                            model.dirs[3 * i + 2] * front.forward.z);
        double z = along;
        if (config.noise) z += dc.depth_noise_per_m2 * along * along * noise.Gauss();
        if (z < dc.min_depth_m || z > dc.max_depth_m) continue;
        const std::uint16_t v =
            static_cast<std::uint16_t>(std::min(65535.0, std::round(z / dc.depth_unit_m)));
        std::memcpy(out.image.pixels.data() + 2 * i, &v, 2);
      }
      Detections(model, seen, out.detections);
      return;
    }
    if (is_lines) {
      out.image = vision::Image::Blank(model.width, model.height, vision::PixelFormat::kGray8);
      for (std::size_t i = 0; i < n; ++i) {
        bool white = canvas.cls[i] == kLine;
        if (config.noise) {
          const double r = noise.Uniform();
          if (white && r < 0.03) white = false;                              // missed line pixels
          if (!white && r > 0.9995 && canvas.cls[i] >= kHall) white = true;  // false positives
        }
        out.image.pixels[i] = white ? 255 : 0;
      }
      LinePoints(canvas, noise, out.detections);
      return;
    }
    out.image = vision::Image::Blank(model.width, model.height, vision::PixelFormat::kRgb8);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint8_t* p = out.image.pixels.data() + 3 * i;
      if (canvas.cls[i] == kNothing) continue;  // outside the mirror: black
      if (canvas.cls[i] == kBlind) {
        p[0] = p[1] = p[2] = 22;  // the camera's own reflection
        continue;
      }
      const double gain = model.gain.empty() ? 1.0 : model.gain[i];
      const double grain = sigma > 0 ? sigma * noise.Gauss() : 0;
      for (int ch = 0; ch < 3; ++ch)
        p[ch] = static_cast<std::uint8_t>(
            std::clamp(canvas.rgb[3 * i + ch] * gain + grain, 0.0, 255.0));
    }
    Detections(model, seen, out.detections);
    std::vector<vision::Detection> line_points;
    if (is_omni) {
      LinePoints(canvas, noise, line_points);
      out.detections.insert(out.detections.end(), line_points.begin(), line_points.end());
    }
    if (lines)
      for (const vision::Detection& d : line_points) {
        const int x = static_cast<int>(std::lround(d.x_px + d.width_px / 2));
        const int y = static_cast<int>(std::lround(d.y_px + d.height_px / 2));
        FillRect(out.image, x - 1, y - 1, x + 1, y + 1, kLinePoint);
      }
    if (detections)
      for (const vision::Detection& d : out.detections) {
        if (d.kind == vision::DetectionKind::kLine) continue;
        DrawBox(out.image, d,
                d.kind == vision::DetectionKind::kBall       ? kBallBox
                : d.kind == vision::DetectionKind::kTeammate ? kTeammateBox
                                                             : kOpponentBox);
      }
  }

  SimConfig world;
  CameraConfig config;
  FieldTexture texture;
  OmniModel omni;
  PinholeModel front;
  double apothem = 0;
};

CameraRenderer::CameraRenderer(const SimConfig& world, const CameraConfig& config)
    : impl_(std::make_unique<Impl>(world, config)) {}
CameraRenderer::~CameraRenderer() = default;

void CameraRenderer::Render(const CameraMoment& moment, const vision::CaptureRequest& request,
                            vision::Capture& out) const {
  impl_->Render(moment, request, out);
}

std::vector<vision::CameraInfo> CameraRenderer::Cameras(const CameraConfig& c) {
  using vision::PixelFormat;
  const vision::OverlayInfo detections{
      kDetectionsOverlay,
      "the ball and the robots the robot's vision found: a box each, a confidence bar under it"};
  const vision::OverlayInfo lines{kLinesOverlay, "the white-line points the robot found (red)"};
  std::vector<vision::CameraInfo> out;
  vision::CameraInfo omni;
  omni.name = kOmniCamera;
  omni.description = "omnidirectional (catadioptric) camera: 360 degrees, forward up";
  omni.width = omni.height = c.omni.size_px;
  omni.format = PixelFormat::kRgb8;
  omni.max_rate_hz = c.max_rate_hz;
  omni.overlays = {detections, lines};
  out.push_back(omni);
  vision::CameraInfo seg = omni;
  seg.name = kLinesCamera;
  seg.description = "the omni camera's white lines only: line pixels white, the rest black";
  seg.format = PixelFormat::kGray8;
  seg.overlays.clear();
  out.push_back(seg);
  vision::CameraInfo rgb;
  rgb.name = kFrontRgbCamera;
  rgb.description = "front depth camera (Kinect), colour image";
  rgb.width = c.front.width_px;
  rgb.height = c.front.height_px;
  rgb.format = PixelFormat::kRgb8;
  rgb.max_rate_hz = c.max_rate_hz;
  rgb.overlays = {detections};
  out.push_back(rgb);
  vision::CameraInfo depth = rgb;
  depth.name = kFrontDepthCamera;
  depth.description = "front depth camera (Kinect), depth image in millimetres, 0 = no reading";
  depth.format = PixelFormat::kDepth16;
  depth.overlays.clear();
  depth.depth_unit_m = c.front.depth_unit_m;
  depth.min_depth_m = c.front.min_depth_m;
  depth.max_depth_m = c.front.max_depth_m;
  out.push_back(depth);
  for (vision::CameraInfo& i : out) i.encodings = vision::EncodingsFor(i.format);
  return out;
}

}  // namespace pbs::sim
