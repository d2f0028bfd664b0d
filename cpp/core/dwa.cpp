#include "gridnav/dwa.hpp"

#include <algorithm>
#include <cmath>

namespace gridnav {
namespace {
constexpr double kPi = 3.14159265358979323846;
inline bool finite(double v) { return std::isfinite(v); }
inline double wrap_angle(double a) {
  // fmod(x, 2 pi) is x itself for |x| < 2 pi (exact): the usual case skips the library call, same bits.
  const double x = a + kPi;
  if (x >= 0.0 && x < 2.0 * kPi) return x - kPi;
  if (x < 0.0 && x > -2.0 * kPi) return (x + 2.0 * kPi) - kPi;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}
inline double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
inline double seg_dist2(double px, double py, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double l2 = ex * ex + ey * ey;
  double t = l2 > 0.0 ? ((px - a.x) * ex + (py - a.y) * ey) / l2 : 0.0;
  t = clampd(t, 0.0, 1.0);
  const double dx = a.x + t * ex - px, dy = a.y + t * ey - py;
  return dx * dx + dy * dy;
}
}  // namespace

Validation DwaLimits::validate() const {
  struct Named { const char* name; double value; };
  const Named positive[] = {{"limits.max_speed", max_speed}, {"limits.max_yaw_rate", max_yaw_rate},
                            {"limits.max_accel", max_accel}, {"limits.max_yaw_accel", max_yaw_accel}};
  for (const Named& f : positive)
    if (!(f.value > 0.0) || !finite(f.value)) return Validation::fail(f.name, "must be finite and > 0");
  if (!finite(min_speed)) return Validation::fail("limits.min_speed", "must be finite");
  if (min_speed > max_speed) return Validation::fail("limits.min_speed", "must be <= max_speed");
  return Validation{};
}

Validation DwaConfig::validate() const {
  const Validation lim = limits.validate();
  if (!lim.ok()) return lim;
  if (v_samples < 1 || v_samples > 1000) return Validation::fail("v_samples", "must be in [1, 1000]");
  if (w_samples < 1 || w_samples > 1000) return Validation::fail("w_samples", "must be in [1, 1000]");
  if (!(dt > 0.0) || !finite(dt)) return Validation::fail("dt", "must be finite and > 0");
  if (!finite(predict_time) || !(predict_time >= dt)) return Validation::fail("predict_time", "must be finite and >= dt");
  if (predict_time / dt > 10000.0) return Validation::fail("predict_time", "must be <= 10000 dt");
  struct Named { const char* name; double value; };
  const Named nonneg[] = {{"robot_radius", robot_radius}, {"goal_tolerance", goal_tolerance},
                          {"weights.heading", weights.heading}, {"weights.clearance", weights.clearance},
                          {"weights.velocity", weights.velocity}, {"weights.path", weights.path},
                          {"k2_min", k2_min}, {"k2_max", k2_max}, {"lookahead", lookahead}};
  for (const Named& f : nonneg)
    if (!(f.value >= 0.0) || !finite(f.value)) return Validation::fail(f.name, "must be finite and >= 0");
  if (k2_min > k2_max) return Validation::fail("k2_min", "must be <= k2_max");
  if (!(clearance_cap > 0.0) || !finite(clearance_cap)) return Validation::fail("clearance_cap", "must be finite and > 0");
  if (!(yaw_rate_share >= 0.0 && yaw_rate_share <= 1.0)) return Validation::fail("yaw_rate_share", "must be in [0, 1]");
  if (!(yaw_reversal_share >= 0.0 && yaw_reversal_share <= 1.0 - yaw_rate_share))
    return Validation::fail("yaw_reversal_share", "must be in [0, 1 - yaw_rate_share]");
  if (!finite(disc_stop_horizon) || !(disc_stop_horizon >= 0.0) || disc_stop_horizon / dt > 10000.0)
    return Validation::fail("disc_stop_horizon", "must be finite, >= 0 and <= 10000 dt");
  return Validation{};
}

int DwaConfig::steps() const {
  const int n = static_cast<int>(std::lround(predict_time / dt));
  return n < 1 ? 1 : n;
}

VelocityWindow dynamic_window(const UnicycleState& s, const DwaLimits& l, double dt) {
  VelocityWindow w;
  const double v = finite(s.v) ? s.v : 0.0, yr = finite(s.w) ? s.w : 0.0;
  w.v_min = clampd(v - l.max_accel * dt, l.min_speed, l.max_speed);
  w.v_max = clampd(v + l.max_accel * dt, l.min_speed, l.max_speed);
  w.w_min = clampd(yr - l.max_yaw_accel * dt, -l.max_yaw_rate, l.max_yaw_rate);
  w.w_max = clampd(yr + l.max_yaw_accel * dt, -l.max_yaw_rate, l.max_yaw_rate);
  return w;
}

int window_samples(double lo, double hi, int n, double current, double* out) {
  if (n < 1) n = 1;
  if (!(hi > lo)) {  // collapsed window (or NaN): one value
    out[0] = lo;
    return 1;
  }
  int m = 0;
  for (int i = 0; i < n; ++i) out[m++] = window_sample(lo, hi, i, n);
  const double tol = kSampleSnap * std::max(1.0, hi - lo);
  const double special[kMaxExtraSamples] = {0.0, current};
  bool zero_in = false;
  for (int k = 0; k < kMaxExtraSamples; ++k) {
    const double v = special[k];
    if (!(v >= lo && v <= hi)) continue;
    if (k == 1 && zero_in && std::fabs(v) <= tol) continue;  // the current command is 0: already there
    if (k == 0) zero_in = true;
    int near = 0;
    for (int i = 1; i < m; ++i)
      if (std::fabs(out[i] - v) < std::fabs(out[near] - v)) near = i;
    if (std::fabs(out[near] - v) <= tol) {  // (never the 0 sample: |current| > tol here)
      out[near] = v;
      continue;
    }
    int pos = m;  // insert in ascending order
    while (pos > 0 && out[pos - 1] > v) {
      out[pos] = out[pos - 1];
      --pos;
    }
    out[pos] = v;
    ++m;
  }
  return m;
}

namespace {
// rollout() with the sine/cosine of the start heading (c0, s0) and of the per-step turn w dt (cd, sd) given:
// the DWA computes them once per cycle and once per yaw rate sample instead of once per candidate.
void rollout_rotated(const UnicycleState& s, double c0, double s0, double v, double w, double cd, double sd,
                     double dt, int steps, Pose2* out) {
  // Exact arc: x(t) = x0 + v/w (sin(th0 + w t) - sin th0), y(t) = y0 - v/w (cos(th0 + w t) - cos th0).
  // The heading's sine/cosine advance by one rotation per step.
  double c = c0, sn = s0;
  const double dth = w * dt;
  double x = s.x, y = s.y, th = s.theta;
  if (std::fabs(dth) < 1e-9) {  // straight
    for (int k = 0; k < steps; ++k) {
      const double c1 = c * cd - sn * sd, s1 = sn * cd + c * sd;
      x += v * dt * c;
      y += v * dt * sn;
      c = c1;
      sn = s1;
      th += dth;
      out[k] = Pose2{x, y, th};  // unwrapped: critics wrap differences
    }
    return;
  }
  const double r = v / w;
  for (int k = 0; k < steps; ++k) {
    const double c1 = c * cd - sn * sd, s1 = sn * cd + c * sd;
    x += r * (s1 - sn);
    y -= r * (c1 - c);
    c = c1;
    sn = s1;
    th += dth;
    out[k] = Pose2{x, y, th};
  }
}

// What rollout_rotated() computes per step that depends on w and the start heading only, once per yaw rate sample:
// turning, the increments (sin - sin_prev, cos - cos_prev) of the heading's sine / cosine; straight, the sine /
// cosine before the step; and the headings. rollout_tabled() then repeats rollout_rotated()'s arithmetic for any v
// (the same poses to the last bit, with about half the operations per pose).
struct ArcTable {
  double* a;   // turning: s1 - sn; straight: c
  double* b;   // turning: c1 - c; straight: sn
  double* th;  // heading after the step
  bool straight;
};
void fill_arc_table(const UnicycleState& s, double c0, double s0, double w, double cd, double sd, double dt, int steps,
                    ArcTable* t) {
  double c = c0, sn = s0, th = s.theta;
  const double dth = w * dt;
  t->straight = std::fabs(dth) < 1e-9;
  for (int k = 0; k < steps; ++k) {
    const double c1 = c * cd - sn * sd, s1 = sn * cd + c * sd;
    if (t->straight) {
      t->a[k] = c;
      t->b[k] = sn;
    } else {
      t->a[k] = s1 - sn;
      t->b[k] = c1 - c;
    }
    c = c1;
    sn = s1;
    th += dth;
    t->th[k] = th;
  }
}
void rollout_tabled(const UnicycleState& s, double v, double w, double dt, int steps, const ArcTable& t, Pose2* out) {
  double x = s.x, y = s.y;
  if (t.straight) {
    for (int k = 0; k < steps; ++k) {
      x += v * dt * t.a[k];
      y += v * dt * t.b[k];
      out[k] = Pose2{x, y, t.th[k]};
    }
    return;
  }
  const double r = v / w;
  for (int k = 0; k < steps; ++k) {
    x += r * t.a[k];
    y -= r * t.b[k];
    out[k] = Pose2{x, y, t.th[k]};
  }
}
}  // namespace

void rollout(const UnicycleState& s, double v, double w, double dt, int steps, Pose2* out) {
  const double dth = w * dt;
  rollout_rotated(s, std::cos(s.theta), std::sin(s.theta), v, w, std::cos(dth), std::sin(dth), dt, steps, out);
}

double distance_to_polyline(Point2 p, const Point2* path, int n, int* seg) {
  if (n <= 0) return 0.0;
  if (n == 1) {
    if (seg) *seg = 0;
    return std::hypot(p.x - path[0].x, p.y - path[0].y);
  }
  double best = 1e300;
  int bi = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double d2 = seg_dist2(p.x, p.y, path[i], path[i + 1]);
    if (d2 < best) {
      best = d2;
      bi = i;
    }
  }
  if (seg) *seg = bi;
  return std::sqrt(best);
}

namespace {
// clearance_hybrid with the exact window scan replaced by the run-length query when `exact` is given (same value).
double hybrid_clearance(const Grid& g, const DistanceField& f, const ExactClearance* exact, Point2 p,
                        double exact_below_m, bool unknown_is_free) {
  if (exact == nullptr) return clearance_hybrid(g, f, p, exact_below_m, unknown_is_free);
  const double res = g.resolution();
  const Point2 q = g.world_to_cell_continuous(p);
  if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < g.width() && q.y < g.height())) return 0.0;
  const int ix = static_cast<int>(q.x), iy = static_cast<int>(q.y);
  const double ox = q.x - ix - 0.5, oy = q.y - iy - 0.5;
  const double off = std::sqrt(ox * ox + oy * oy) * res;
  const double lb = f.at(ix, iy) - off - 0.7071067811865476 * res;
  if (lb >= exact_below_m) {
    const double border = std::min(std::min(q.x, g.width() - q.x), std::min(q.y, g.height() - q.y)) * res;
    return std::min(std::max(lb, f.clearance(p)), border);
  }
  return exact->clearance_cell(q.x, q.y, exact_below_m + res, distance_upper_bound(f.at(ix, iy), off, res));
}

bool segment_clear(Point2 a, Point2 b, const Grid& g, const DistanceField& f, const ExactClearance* exact,
                   double radius, bool unknown_is_free) {
  // Sphere tracing: clearance is 1-Lipschitz, so the next point that could be closer than `radius` is at
  // least (clearance - radius) further; never step more than a quarter cell beyond that bound.
  const double len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
  const double min_step = 0.25 * f.resolution();
  double s = 0.0;
  while (true) {
    const double t = len > 0.0 ? std::min(s, len) / len : 0.0;
    const double cl = hybrid_clearance(g, f, exact, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)},
                                       radius + f.resolution(), unknown_is_free);
    if (cl < radius) return false;
    if (s >= len) return true;
    s += std::max(min_step, cl - radius - 0.25 * f.resolution());
  }
}
}  // namespace

Point2 select_subgoal(const Point2* path, int n, Point2 pos, const Grid& grid, const DistanceField& field,
                      double robot_radius_m, double lookahead_m, bool unknown_is_free, int* segment,
                      const ExactClearance* exact) {
  if (n <= 1) {
    if (segment) *segment = 0;
    return n == 1 ? path[0] : pos;
  }
  int seg = 0;
  distance_to_polyline(pos, path, n, &seg);
  // u(h) = 1 - n1(h) / n2 grows as n1 (remaining length to the goal) shrinks, so the arg-max is the passable
  // candidate farthest along the path: walk forward from the robot's projection and keep the last passable
  // node; n2 only rescales u and does not change the choice.
  const double need = robot_radius_m;
  const double step = std::max(0.5 * field.resolution(), 1e-3);
  Point2 best = path[std::min(seg + 1, n - 1)];
  int best_seg = std::min(seg + 1, n - 1) - 1 < 0 ? 0 : std::min(seg + 1, n - 1) - 1;
  bool found = false;
  // projection of pos on the closest segment
  const Point2 a = path[seg], b = path[seg + 1];
  const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
  const double t0 = l2 > 0.0 ? clampd(((pos.x - a.x) * ex + (pos.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
  // 1. Forward: the last path point (segment i_end, offset s_end) before the path leaves the lookahead.
  int i_end = seg;
  double s_end = t0 * std::sqrt(l2);
  double arc = 0.0;
  bool beyond = false;
  for (int i = seg; i + 1 < n && !beyond; ++i) {
    const Point2 p0 = path[i], p1 = path[i + 1];
    const double len = std::hypot(p1.x - p0.x, p1.y - p0.y);
    const double s_start = (i == seg) ? t0 * len : 0.0;
    for (double s = s_start + step;; s += step) {
      const double ss = s >= len ? len : s;
      const double f = len > 0.0 ? ss / len : 1.0;
      if (std::hypot(p0.x + f * (p1.x - p0.x) - pos.x, p0.y + f * (p1.y - p0.y) - pos.y) > lookahead_m) {
        beyond = true;
        break;
      }
      i_end = i;
      s_end = ss;
      if (s >= len) break;
    }
    arc += len - s_start;
    if (arc > 4.0 * lookahead_m) break;
  }
  // 2. Backward: the first passable point from the far end maximises u (the farthest along the path).
  for (int i = i_end; i >= seg && !found; --i) {
    const Point2 p0 = path[i], p1 = path[i + 1];
    const double len = std::hypot(p1.x - p0.x, p1.y - p0.y);
    const double s_lo = (i == seg) ? t0 * len : 0.0;
    for (double s = (i == i_end ? s_end : len); s > s_lo; s -= step) {
      const double f = len > 0.0 ? s / len : 1.0;
      const Point2 h{p0.x + f * (p1.x - p0.x), p0.y + f * (p1.y - p0.y)};
      if (std::hypot(h.x - pos.x, h.y - pos.y) > lookahead_m) continue;
      if (segment_clear(pos, h, grid, field, exact, need, unknown_is_free)) {
        best = h;
        best_seg = i;
        found = true;
        break;
      }
    }
  }
  (void)found;
  if (segment) *segment = best_seg;
  return best;
}

// ---- critics ---------------------------------------------------------------------------------
bool HeadingCritic::prepare(const CriticContext& ctx) {
  target_ = ctx.heading_target;
  return true;
}

double HeadingCritic::score(const TrajectoryView& t) {
  const Pose2& e = t.poses[t.size - 1];
  const double dx = target_.x - e.x, dy = target_.y - e.y;
  if (dx * dx + dy * dy < 1e-12) return 0.0;
  return std::fabs(wrap_angle(std::atan2(dy, dx) - e.theta));
}

bool ClearanceCritic::prepare(const CriticContext& ctx) {
  ctx_ = ctx;
  axis_aligned_ = ctx.grid->origin_yaw() == 0.0;
  ox_ = ctx.grid->origin().x;
  oy_ = ctx.grid->origin().y;
  inv_res_ = 1.0 / ctx.grid->resolution();
  near_.clear();
  // Sized for every disc given (the near ones vary from cycle to cycle): no allocation per cycle.
  const std::size_t nd = static_cast<std::size_t>(ctx.disc_count > 0 ? ctx.disc_count : 0);
  if (near_.capacity() < nd) {
    near_.reserve(nd);
    disc_next_.reserve(nd);
    near_speed_.reserve(nd);
  }
  const DwaConfig& c = *ctx.config;
  const double reach = std::max(std::fabs(c.limits.max_speed), std::fabs(c.limits.min_speed)) * c.predict_time +
                       c.robot_radius + c.clearance_cap;
  // A disc matters while it can reach the rollout's neighbourhood within the horizon, or the braked stop
  // (inside that neighbourhood) within disc_stop_horizon.
  const double disc_time = std::max(c.predict_time, c.disc_stop_horizon);
  for (int i = 0; i < ctx.disc_count; ++i) {
    const MovingDisc& d = ctx.discs[i];
    const double dist = std::hypot(d.x - ctx.state.x, d.y - ctx.state.y) - d.radius;
    if (dist <= reach + std::hypot(d.vx, d.vy) * disc_time) near_.push_back(d);
  }
  disc_next_.resize(near_.size());
  near_speed_.resize(near_.size());
  disc_speed_max_ = 0.0;
  for (std::size_t i = 0; i < near_.size(); ++i) {
    near_speed_[i] = std::hypot(near_[i].vx, near_[i].vy);
    disc_speed_max_ = std::max(disc_speed_max_, near_speed_[i]);
  }
  if (static_cast<int>(bounds_.size()) < c.steps()) {
    bounds_.resize(static_cast<std::size_t>(c.steps()));
    open_.resize(static_cast<std::size_t>(c.steps()));
  }
  field_ = ctx.field->data();
  grid_width_ = ctx.grid->width();
  width_m_ = ctx.grid->width();
  height_m_ = ctx.grid->height();
  res_ = ctx.grid->resolution();
  radius_ = c.robot_radius;
  exact_within_ = c.robot_radius + c.clearance_cap;
  // The field's bounds are about 1.6 cells wide: on cells as large as the exact query's reach (1 m cells for
  // a 0.2 m robot) every pose would be undecided, so it is queried exactly at once, and the Lipschitz skipping
  // then works from exact values.
  exact_first_ = res_ >= 0.5 * exact_within_;
  now_static_ = c.swept_collision ? static_clearance(ctx.state.x, ctx.state.y) : 0.0;
  now_disc_ = 1e300;
  for (const MovingDisc& d : near_)
    now_disc_ = std::min(now_disc_, std::hypot(d.x - ctx.state.x, d.y - ctx.state.y) - d.radius - c.robot_radius);
  return true;
}

inline void ClearanceCritic::static_bounds(double x, double y, StaticBounds* b) const {
  if (axis_aligned_) {
    b->qx = (x - ox_) * inv_res_;
    b->qy = (y - oy_) * inv_res_;
  } else {
    const Point2 q = ctx_.grid->world_to_cell_continuous({x, y});
    b->qx = q.x;
    b->qy = q.y;
  }
  const double qx = b->qx, qy = b->qy;
  b->exact = false;
  if (!(qx >= 0.0 && qy >= 0.0 && qx < width_m_ && qy < height_m_)) {
    b->lo = b->hi = -radius_;  // outside the map counts as blocked
    b->exact = true;
    return;
  }
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
  const double fx = qx - ix - 0.5, fy = qy - iy - 0.5;
  const double off = std::sqrt(fx * fx + fy * fy) * res_;
  const double d = field_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_width_) + static_cast<std::size_t>(ix)];
  const double border = std::min(std::min(qx, width_m_ - qx), std::min(qy, height_m_ - qy)) * res_;
  const double lb = distance_lower_bound(d, off, res_);
  // Only clearances below clearance_cap change the score (score = cap - min(clearance, cap)) and only
  // those below 0 reject, so the exact distance is needed only within robot_radius + cap of an obstacle.
  if (lb >= exact_within_) {
    // The obstacle is farther than that (the border is exact): a lower bound >= cap, as good as the value.
    b->lo = std::min(lb, border) - radius_;
    b->hi = border < lb ? b->lo : 1e300;
    b->exact = true;
    return;
  }
  b->upper = distance_upper_bound(d, off, res_);
  if (exact_first_) {  // coarse cells: the field's bounds are useless, the exact query is cheap (a few columns)
    b->lo = b->hi = exact_static(*b, ctx_.config->clearance_cap);
    b->exact = true;
    return;
  }
  b->lo = std::min(lb, border) - radius_;
  b->hi = std::min(b->upper, border) - radius_ + 1e-12;  // (rounding: stay an upper bound of the exact value)
}

double ClearanceCritic::exact_static(const StaticBounds& b, double below) const {
  // clearance_cell returns min(distance, max_m) exactly, and its scan narrows with max_m.
  const DwaConfig& c = *ctx_.config;
  const double within = std::min(c.robot_radius + c.clearance_cap, c.robot_radius + below);
  if (!(within > 0.0)) return std::min(b.lo, below);  // nothing can be below `below`: b.lo >= -radius
  const double st = ctx_.exact != nullptr ? ctx_.exact->clearance_cell(b.qx, b.qy, within, b.upper)
                                          : clearance_exact_cell(*ctx_.grid, b.qx, b.qy, within, c.unknown_is_free);
  return st - c.robot_radius;
}

double ClearanceCritic::static_clearance(double x, double y) const {
  StaticBounds b;
  static_bounds(x, y, &b);
  return b.exact ? b.lo : exact_static(b, ctx_.config->clearance_cap);
}

double ClearanceCritic::clearance_at(double x, double y, double t_s) const {
  const double r = ctx_.config->robot_radius;
  double best = static_clearance(x, y);
  const_cast<ClearanceCritic*>(this)->last_static_ = true;
  for (const MovingDisc& d : near_) {
    const double dx = d.x + d.vx * t_s - x, dy = d.y + d.vy * t_s - y;
    const double cl = std::sqrt(dx * dx + dy * dy) - d.radius - r;
    if (cl < best) {
      best = cl;
      const_cast<ClearanceCritic*>(this)->last_static_ = false;
    }
  }
  return best;
}

namespace {
// Next pose index that must be evaluated after pose k, whose clearance exceeds the cap by `slack` (m), when the
// clearance can drop by at most `rate` (m) per pose: poses k + 1 .. k + floor(slack / rate) stay above the cap.
inline int next_needed(int k, double slack, double rate, int n) {
  if (!(slack > 0.0)) return k + 1;
  if (!(rate > 0.0)) return n;
  const double m = slack / rate;
  return m >= static_cast<double>(n) ? n : k + 1 + static_cast<int>(m);
}
}  // namespace

double ClearanceCritic::pose_score(const TrajectoryView& t) {
  const double cap = ctx_.config->clearance_cap, r = radius_;
  const double brake = t.v * t.v / (2.0 * ctx_.config->limits.max_accel) + std::fabs(t.v) * t.dt;
  // Consecutive poses of the arc are at most |v| dt apart (chord <= arc) and clearance is 1-Lipschitz:
  // S_k >= S_j - |k - j| |v| dt. kMargin guards the rounding of these bounds.
  constexpr double kMargin = 1e-9;
  const double step = std::fabs(t.v) * t.dt;
  const int nd = static_cast<int>(near_.size());
  for (int d = 0; d < nd; ++d) disc_next_[d] = 0;
  if (static_cast<int>(bounds_.size()) < t.size) {  // (tests only: prepare() sized them for the config)
    bounds_.resize(static_cast<std::size_t>(t.size));
    open_.resize(static_cast<std::size_t>(t.size));
  }
  if (++stamp_ == 0) {  // (wrapped: no pose may look evaluated)
    for (StaticBounds& b : bounds_) b.stamp = 0;
    stamp_ = 1;
  }
  const unsigned stamp = stamp_;
  StaticBounds* const bounds = bounds_.data();
  int* const open = open_.data();  // poses whose static clearance is still undecided (lo < hi), in order
  int n_open = 0;
  int static_next = 0;
  double min_known = cap;  // min(cap, exact disc clearances, static values known exactly or bounds >= cap)
  double s_last = -1e300;  // a lower bound of the static clearance at pose k_last (Lipschitz anchor)
  int k_last = 0;
  double run_ub = cap;  // upper bound of min(clearance, cap) over the poses seen so far
  // 1. In pose order: field bounds of the static clearance (lo <= S <= hi), exact disc clearances. The first
  //    contact decides; a pose whose bounds straddle 0 is resolved exactly (an exact query capped just above
  //    contact: its scan covers only the cells within the robot radius). Poses proven >= run_ub are skipped.
  for (int k = 0; k < t.size; ++k) {
    if (k < static_next && nd == 0) {  // nothing to evaluate before static_next
      k = static_next - 1;
      continue;
    }
    const double x = t.poses[k].x, y = t.poses[k].y;
    double dyn = 1e300;
    if (nd > 0) {
      const double tk = (k + 1) * t.dt;
      for (int d = 0; d < nd; ++d) {
        if (k < disc_next_[d]) continue;
        const MovingDisc& m = near_[d];
        const double dx = m.x + m.vx * tk - x, dy = m.y + m.vy * tk - y;
        const double dcl = std::sqrt(dx * dx + dy * dy) - m.radius - r;
        if (dcl < dyn) dyn = dcl;
        disc_next_[d] = next_needed(k, dcl - cap - kMargin, step + near_speed_[d] * t.dt, t.size);
      }
      if (dyn <= 0.0 && ctx_.config->disc_stop_horizon > 0.0) {
        // The braked-stop test decides (score()); the rollout scores zero clearance and the static part goes on:
        // a static contact within the braking distance still rejects.
        if (contact_k_ < 0) contact_k_ = k;
        contact_disc_ = true;
        dyn = 0.0;
      } else if (dyn <= 0.0) {  // a disc is in contact; the static part only decides the reason
        if (std::fabs(t.v) * (k * t.dt) <= brake || k == 0) {
          double st = 1e300;
          if (k >= static_next) {
            StaticBounds& sb = bounds[k];
            static_bounds(x, y, &sb);
            st = sb.exact ? sb.lo : exact_static(sb, cap);
          }
          last_static_ = !(dyn < st);
          reason_ = last_static_ ? "collision_static" : "collision_moving";
          return -1.0;
        }
        contact_k_ = k;
        return cap;
      }
      if (dyn < min_known) min_known = dyn;
      if (dyn < run_ub) run_ub = dyn;
      if (k < static_next) continue;  // static part skipped: proven >= run_ub
    }
    StaticBounds& sb = bounds[k];
    static_bounds(x, y, &sb);
    sb.stamp = stamp;  // (sb.lo stays a lower bound of the distance - radius: swept_contact() reuses it)
    if (!sb.exact) {
      const double lip = s_last - (k - k_last) * step - kMargin;
      if (lip > sb.lo) sb.lo = lip;
      if (sb.lo <= 0.0 && sb.hi > 0.0) {
        const double e = exact_static(sb, kContactProbe);
        if (e < kContactProbe) {
          sb.lo = sb.hi = e;
          sb.exact = true;
        } else {
          sb.lo = kContactProbe;  // S >= the probe: no contact here
        }
        s_last = e;
        k_last = k;
      }
    }
    if (sb.exact) {
      s_last = sb.lo;
      k_last = k;
      if (sb.lo < min_known) min_known = sb.lo;
    } else {
      open[n_open++] = k;
    }
    if (sb.hi <= 0.0) {  // static contact (hi is exact wherever lo <= 0)
      // Travelled arc before the contact: the robot must be able to stop before it (Fox et al. 1997).
      if (std::fabs(t.v) * (k * t.dt) <= brake || k == 0) {
        last_static_ = true;  // (dyn > 0 >= the static clearance)
        reason_ = "collision_static";
        return -1.0;
      }
      if (contact_k_ < 0 || k < contact_k_) contact_k_ = k;
      static_k_ = k;
      return cap;
    }
    // The minimum over the rollout is <= run_ub. The next poses' static clearances are >= lo - j |v| dt, so
    // those that stay >= run_ub can neither be in contact (run_ub > 0) nor hold the minimum: they are skipped
    // (on a pose known to be >= cap this is the cap rule).
    if (sb.hi < run_ub) run_ub = sb.hi;
    static_next = next_needed(k, sb.lo - run_ub - kMargin, step, t.size);
  }
  // 2. No contact: m = min over poses of min(S, discs, cap). Known values bound it from above (ub); an open pose
  //    whose lower bound (the field's, tightened by the Lipschitz bound from the last exact query) is not below
  //    ub cannot hold the minimum (branch and bound); any other is queried exactly, capped at ub (only a value
  //    below ub changes m, and the cap narrows the query's scan). The open pose with the smallest upper bound
  //    is queried first, then the others outwards from it.
  double ub = min_known;
  int first = -1;
  for (int i = 0; i < n_open; ++i) {
    const StaticBounds& sb = bounds[open[i]];
    if (sb.lo < ub && (first < 0 || sb.hi < bounds[open[first]].hi)) first = i;
  }
  if (first < 0) return cap - ub;
  const double s_first = exact_static(bounds[open[first]], ub);  // min(S, ub): a lower bound of S in any case
  ub = std::min(ub, s_first);
  if (s_first > bounds[open[first]].lo) bounds[open[first]].lo = s_first;  // (for swept_contact())
  for (int dir = -1; dir <= 1; dir += 2) {
    double s_prev = s_first;
    int k_prev = open[first];
    for (int i = first + dir; i >= 0 && i < n_open; i += dir) {
      const int k = open[i];
      StaticBounds& sb = bounds[k];
      const double lip = s_prev - std::abs(k - k_prev) * step - kMargin;
      if (std::max(sb.lo, lip) >= ub) continue;
      s_prev = exact_static(sb, ub);
      k_prev = k;
      if (s_prev > sb.lo) sb.lo = s_prev;  // (for swept_contact(); this pose is not looked at again here)
      if (s_prev < ub) ub = s_prev;
    }
  }
  return cap - ub;
}

// ---- moving discs and the arc between poses (score() = pose_score() + these tests) -------------------------------
namespace {
// Position at time tau (s) on the arc of constant (v, w) from s (the rollout's formula, evaluated directly).
inline Point2 arc_point(const UnicycleState& s, double v, double w, double tau) {
  if (std::fabs(w * tau) < 1e-9) return Point2{s.x + v * tau * std::cos(s.theta), s.y + v * tau * std::sin(s.theta)};
  const double r = v / w, th = s.theta + w * tau;
  return Point2{s.x + r * (std::sin(th) - std::sin(s.theta)), s.y - r * (std::cos(th) - std::cos(s.theta))};
}
}  // namespace

double ClearanceCritic::clearance_on_arc(const TrajectoryView& t, double tau, bool discs, bool* is_static) const {
  const Point2 p = arc_point(ctx_.state, t.v, t.w, tau);
  const double st = static_clearance(p.x, p.y);
  double dyn = 1e300;
  if (discs)
    for (const MovingDisc& d : near_)
      dyn = std::min(dyn, std::hypot(d.x + d.vx * tau - p.x, d.y + d.vy * tau - p.y) - d.radius - radius_);
  *is_static = !(dyn < st);
  return std::min(st, dyn);
}

int ClearanceCritic::swept_contact(const TrajectoryView& t, int k_end, bool discs, bool* is_static) const {
  discs = discs && !near_.empty();
  // min(static, discs) changes by at most lip per second along the arc (1-Lipschitz in position; the robot moves
  // at |v|, a disc at its speed): on [ta, tb] it is >= (f(ta) + f(tb) - lip (tb - ta)) / 2.
  const double lip = std::fabs(t.v) + (discs ? disc_speed_max_ : 0.0);
  constexpr double kTol = 1e-6;   // m: a segment still undecided at this length counts as a contact
  constexpr int kBudget = 256;    // clearance evaluations per segment before it counts as a contact
  // Lower bounds of the pose values suffice where they prove a segment clear (the test is monotone in fa and fb,
  // also in floating point); only where they do not are the values computed, exactly as without the bounds, so
  // the result is the same bit for bit (the values come from the same code; a value pose_score() had is only
  // used as a bound, so nothing depends on two call sites rounding alike). The bounds: what pose_score() knew
  // (bounds_), and the previous pose's bound minus the step (chord <= arc, 1-Lipschitz), capped at the cap
  // (static_clearance() >= min(distance - radius, cap), and above the cap pose_score()'s lo need not bound it).
  constexpr double kMargin = 1e-9;  // m: rounding of the bounds
  const double cap = ctx_.config->clearance_cap, step = std::fabs(t.v) * t.dt;
  struct Piece { double ta, fa, tb, fb; };
  Piece stack[64];
  // The value at pose k: static_clearance(), then the discs at the pose's time (*sb: the static one is lower).
  auto value = [&](int k, double st, bool* sb) {
    const double tb = (k + 1) * t.dt;
    *sb = true;
    double f = st;
    if (discs)
      for (const MovingDisc& d : near_) {
        const double c = std::hypot(d.x + d.vx * tb - t.poses[k].x, d.y + d.vy * tb - t.poses[k].y) - d.radius - radius_;
        if (c < f) {
          f = c;
          *sb = false;
        }
      }
    return f;
  };
  double fa = discs ? std::min(now_static_, now_disc_) : now_static_;
  bool fa_value = true;   // fa is the value (else a lower bound)
  double s_lo = now_static_;  // lower bound of the static clearance at the previous pose
  if (k_end >= t.size) k_end = t.size - 1;
  const int n_known = static_cast<int>(bounds_.size());
  for (int k = 0; k <= k_end; ++k) {
    const double tb = (k + 1) * t.dt;
    bool sb = true;
    double lo = std::min(s_lo - step - kMargin, cap);
    if (k < n_known && bounds_[static_cast<std::size_t>(k)].stamp == stamp_)
      lo = std::max(lo, std::min(bounds_[static_cast<std::size_t>(k)].lo, cap) - kMargin);
    const double fb_lo = value(k, lo, &sb);
    if (fb_lo > 0.0 && ((fa_value && !(fa > 0.0)) || 0.5 * (fa + fb_lo - lip * t.dt) > 0.0)) {
      fa = fb_lo;  // clear: go on with the lower bounds
      fa_value = false;
      s_lo = lo;
      continue;
    }
    const double st = static_clearance(t.poses[k].x, t.poses[k].y);
    const double fb = value(k, st, &sb);
    s_lo = st;
    if (fb <= 0.0) {
      *is_static = sb;
      return k;
    }
    if (!fa_value) {  // the bounds did not prove the segment clear: the previous pose's value, as without them
      bool sa = true;
      fa = value(k - 1, static_clearance(t.poses[k - 1].x, t.poses[k - 1].y), &sa);
    }
    // (fa <= 0: the robot is in contact now, which no command changes; the segment is not held against it.)
    if (fa > 0.0 && !(0.5 * (fa + fb - lip * t.dt) > 0.0)) {
      int n = 0, evals = 0;
      stack[n++] = Piece{k * t.dt, fa, tb, fb};
      while (n > 0) {
        const Piece q = stack[--n];
        if (0.5 * (q.fa + q.fb - lip * (q.tb - q.ta)) > 0.0) continue;
        bool st2 = true;
        if (lip * (q.tb - q.ta) < kTol || ++evals > kBudget || n + 2 > 64) {
          clearance_on_arc(t, 0.5 * (q.ta + q.tb), discs, &st2);
          *is_static = st2;
          return k;
        }
        const double tm = 0.5 * (q.ta + q.tb);
        const double fm = clearance_on_arc(t, tm, discs, &st2);
        if (fm <= 0.0) {
          *is_static = st2;
          return k;
        }
        stack[n++] = Piece{tm, fm, q.tb, q.fb};
        stack[n++] = Piece{q.ta, q.fa, tm, fm};
      }
    }
    fa = fb;
    fa_value = true;
  }
  return -1;
}

int ClearanceCritic::braked_disc_contact(const TrajectoryView& t, int brake_step, double* clearance) const {
  const DwaConfig& c = *ctx_.config;
  const int n = std::max(1, static_cast<int>(std::lround(c.disc_stop_horizon / t.dt)));
  const double speed = std::fabs(t.v), dv = c.limits.max_accel * t.dt;
  if (brake_step < 1) brake_step = 1;
  double u = speed, arc = 0.0, prev = now_disc_;
  Point2 p{ctx_.state.x, ctx_.state.y};
  for (int j = 0; j < n; ++j) {
    const double tj = (j + 1) * t.dt;
    if (j < brake_step && j < t.size) {  // the candidate's own poses until braking starts
      p = Point2{t.poses[j].x, t.poses[j].y};
      arc = speed * tj;
    } else {
      u = std::max(0.0, u - dv);  // full deceleration along the candidate's arc (v and w scaled together, as Dwa brakes)
      if (u > 0.0) {
        arc += u * t.dt;
        p = arc_point(ctx_.state, t.v, t.w, arc / speed);
      }
    }
    double cl = 1e300;
    for (const MovingDisc& d : near_)
      cl = std::min(cl, std::hypot(d.x + d.vx * tj - p.x, d.y + d.vy * tj - p.y) - d.radius - radius_);
    if (cl <= 0.0 || !(0.5 * (cl + prev - (u + disc_speed_max_) * t.dt) > 0.0)) {
      *clearance = std::min(cl, 0.0);
      return j;
    }
    prev = cl;
  }
  return -1;
}

double ClearanceCritic::score(const TrajectoryView& t) {
  contact_k_ = -1;
  contact_disc_ = false;
  braked_reject_ = false;
  static_k_ = -1;
  double cost = pose_score(t);
  if (cost < 0.0 || t.size <= 0) return cost;
  const DwaConfig& c = *ctx_.config;
  const double cap = c.clearance_cap;
  const bool braked_test = c.disc_stop_horizon > 0.0 && !near_.empty();
  if (c.swept_collision) {
    const double brake = t.v * t.v / (2.0 * c.limits.max_accel) + std::fabs(t.v) * t.dt;
    int k = -1;
    bool st = true;
    if (contact_k_ < 0) {
      // No contact at a pose: cap - cost is the exact minimum over the poses; when it and the start are more than
      // half a step clear, every segment is (the Lipschitz bound), which is the usual case.
      const double lip_dt = (std::fabs(t.v) + disc_speed_max_) * t.dt;
      if (!(std::min(cap - cost, std::min(now_static_, now_disc_)) > 0.5 * lip_dt + 1e-9))
        k = swept_contact(t, t.size - 1, true, &st);
    } else {
      // A contact later on the rollout: the arc within the braking distance must be statically clear (the braked
      // robot drives along it); those poses passed, the segments between them are checked here.
      int kb = 0;
      while (kb + 1 < t.size && std::fabs(t.v) * ((kb + 1) * t.dt) <= brake) ++kb;
      k = swept_contact(t, kb, false, &st);
    }
    if (k >= 0) {
      const bool within = std::fabs(t.v) * (k * t.dt) <= brake || k == 0;
      if (within && (st || !braked_test)) {
        last_static_ = st;
        reason_ = st ? "collision_static" : "collision_moving";
        return -1.0;
      }
      if (!st) contact_disc_ = true;
      if (st && (static_k_ < 0 || k < static_k_)) static_k_ = k;
      if (contact_k_ < 0 || k < contact_k_) contact_k_ = k;
      cost = cap;
    }
  }
  // Inevitable collision states: the rollout meets something, so it is no escape by itself; the candidate is
  // admissible only if braking (after its first dt) keeps clear of the discs up to disc_stop_horizon.
  // Two braking manoeuvres are tried: at once (after the first dt), and, when the rollout meets the static map
  // first, as late as the static map allows (the robot drives on and stops in front of the obstacle, which
  // outruns a disc coming from behind).
  if (braked_test && contact_k_ >= 0) {
    double cl = 0.0;
    int j = braked_disc_contact(t, 1, &cl);
    if (j >= 0 && static_k_ >= 0 && t.v != 0.0) {
      const double speed = std::fabs(t.v);
      const int late = static_cast<int>(std::floor((speed * static_k_ * t.dt - t.v * t.v / (2.0 * c.limits.max_accel)) /
                                                   (speed * t.dt)));
      double cl2 = 0.0;
      const int j2 = late > 1 ? braked_disc_contact(t, late, &cl2) : j;
      if (j2 < 0 || j2 > j || (j2 == j && cl2 > cl)) {
        j = j2;
        cl = cl2;
      }
    }
    if (j >= 0) {
      braked_reject_ = true;
      contact_time_ = std::max(j, contact_k_) * t.dt + t.dt;
      contact_clearance_ = cl;
      last_static_ = false;
      reason_ = "collision_moving";
      return -1.0;
    }
  }
  return cost;
}

bool VelocityCritic::prepare(const CriticContext& ctx) {
  limits_ = ctx.config->limits;
  share_ = ctx.config->yaw_rate_share;
  reversal_share_ = use_reversal_cost ? ctx.config->yaw_reversal_share : 0.0;
  w_now_ = std::isfinite(ctx.state.w) ? ctx.state.w : 0.0;
  return true;
}

double VelocityCritic::score(const TrajectoryView& t) {
  const double range = limits_.max_speed - limits_.min_speed;
  const double lin = range > 0.0 ? (limits_.max_speed - t.v) / range : 0.0;
  double cost = (1.0 - share_ - reversal_share_) * lin + share_ * std::fabs(t.w) / limits_.max_yaw_rate;
  if (reversal_share_ > 0.0 && t.w * w_now_ < 0.0) cost += reversal_share_ * std::fabs(t.w - w_now_) / (2.0 * limits_.max_yaw_rate);
  return cost;
}

bool PathDistanceCritic::prepare(const CriticContext& ctx) {
  local_.clear();
  if (ctx.path == nullptr || ctx.path_size < 1) return false;
  // Sized for the whole path once (the pruned pieces vary from cycle to cycle): no allocation per cycle.
  const std::size_t cap = static_cast<std::size_t>(ctx.path_size) + 1;
  if (local_.capacity() < 2 * cap) local_.reserve(2 * cap);
  if (ahead_.capacity() < 2 * cap) ahead_.reserve(2 * cap);
  if (order_.capacity() < cap) order_.reserve(cap);
  if (seg_d_.capacity() < cap) seg_d_.reserve(cap);
  const DwaConfig& c = *ctx.config;
  const Point2 pos{ctx.state.x, ctx.state.y};
  if (ctx.path_size == 1) {
    local_.push_back(ctx.path[0]);
    local_.push_back(ctx.path[0]);
    bound_ = std::hypot(pos.x - ctx.path[0].x, pos.y - ctx.path[0].y) +
             std::max(std::fabs(c.limits.max_speed), std::fabs(c.limits.min_speed)) * c.predict_time + 1e-9;
    sort_by_distance(pos);
    return true;
  }
  // Exact pruning: every scored pose lies within R of the robot, so its distance to the path is at most
  // D0 + R (D0 = robot-to-path distance); a segment farther than D0 + 2R from the robot cannot be closest.
  const double R = std::max(std::fabs(c.limits.max_speed), std::fabs(c.limits.min_speed)) * c.predict_time;
  int seg = 0;
  const double d0 = distance_to_polyline(pos, ctx.path, ctx.path_size, &seg);
  const double lim2 = (d0 + 2.0 * R + 1e-9) * (d0 + 2.0 * R + 1e-9);
  bound_ = d0 + R + 1e-9;
  // Only the path AHEAD of the robot counts: the polyline from the robot's projection P on its closest
  // segment to the goal. Measured against the whole polyline, a rollout driving back along the path already
  // travelled scored as well as one driving forward, so once the robot had turned at a tight bend it kept
  // driving back to the start (stuck). Poses behind P now score their distance to P. d0 = |pos - P|, so
  // the bound D0 + R is unchanged.
  {
    const Point2 a = ctx.path[seg], b = ctx.path[seg + 1];
    const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
    const double t0 = l2 > 0.0 ? clampd(((pos.x - a.x) * ex + (pos.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
    ahead_.clear();
    ahead_.push_back(Point2{a.x + t0 * ex, a.y + t0 * ey});
    for (int i = seg + 1; i < ctx.path_size; ++i) ahead_.push_back(ctx.path[i]);
  }
  const Point2* path = ahead_.data();
  const int path_size = static_cast<int>(ahead_.size());
  // Walk the path merging runs whose interior vertices lie within kPathTolerance of the chord (straight
  // and nearly straight runs become one segment; distances change by at most 1 mm).
  constexpr double kPathTolerance = 1e-3;
  int ia = 0;
  int ib = 1;
  while (ib < path_size) {
    int end = ib;
    while (end + 1 < path_size) {
      const Point2 a = path[ia], n = path[end + 1];
      bool ok = true;
      for (int k = ia + 1; k <= end && ok; ++k) ok = seg_dist2(path[k].x, path[k].y, a, n) <= kPathTolerance * kPathTolerance;
      if (!ok) break;
      ++end;
    }
    const Point2 a = path[ia], b = path[end];
    if (seg_dist2(pos.x, pos.y, a, b) <= lim2) {
      local_.push_back(a);
      local_.push_back(b);
    }
    ia = end;
    ib = end + 1;
  }
  if (local_.empty()) return false;
  sort_by_distance(pos);
  return true;
}

void PathDistanceCritic::sort_by_distance(Point2 pos) {
  // Nearest segment first, so that score() can stop early (ahead_ is free again: reused as scratch).
  robot_ = pos;
  const int m = static_cast<int>(local_.size()) / 2;
  order_.resize(static_cast<std::size_t>(m));
  seg_d_.resize(static_cast<std::size_t>(m));
  for (int s = 0; s < m; ++s) {
    order_[s] = s;
    seg_d_[s] = std::sqrt(seg_dist2(pos.x, pos.y, local_[2 * s], local_[2 * s + 1]));
  }
  std::sort(order_.begin(), order_.end(), [this](int a, int b) { return seg_d_[a] < seg_d_[b]; });
  ahead_.assign(local_.begin(), local_.end());
  for (int s = 0; s < m; ++s) {
    local_[2 * s] = ahead_[2 * order_[s]];
    local_[2 * s + 1] = ahead_[2 * order_[s] + 1];
  }
  for (int s = 0; s < m; ++s) seg_d_[s] = std::sqrt(seg_dist2(pos.x, pos.y, local_[2 * s], local_[2 * s + 1]));
}

double PathDistanceCritic::score(const TrajectoryView& t) {
  double sum = 0.0;
  const int m = static_cast<int>(local_.size()) / 2;
  for (int j = 1; j <= 5; ++j) {
    // pose at t = j T / 5: index round(j size / 5) - 1 (j size / 5 is never a half-integer)
    int k = (2 * j * t.size + 5) / 10 - 1;
    k = k < 0 ? 0 : (k >= t.size ? t.size - 1 : k);
    const double px = t.poses[k].x, py = t.poses[k].y;
    const double rho = std::sqrt((px - robot_.x) * (px - robot_.x) + (py - robot_.y) * (py - robot_.y));
    double best2 = 1e300, best = 1e300;
    for (int s = 0; s < m; ++s) {
      // |p - segment| >= |robot - segment| - |p - robot|: no later (farther) segment can be closer.
      if (seg_d_[s] - rho > best + 1e-12) break;
      const double d2 = seg_dist2(px, py, local_[2 * s], local_[2 * s + 1]);
      if (d2 < best2) {
        best2 = d2;
        best = std::sqrt(d2);
      }
    }
    sum += best;
  }
  return sum / 5.0;
}

// ---- planner ---------------------------------------------------------------------------------
Dwa::Dwa(const DwaConfig& config, bool optimized) : config_(config), optimized_(optimized) {
  critics_[0] = &heading_;
  critics_[1] = &clearance_;
  critics_[2] = &velocity_;
  critics_[3] = &path_;
  const int nv = std::max(1, config_.v_samples) + kMaxExtraSamples, nw = std::max(1, config_.w_samples) + kMaxExtraSamples;
  const int n = nv * nw;
  v_axis_.resize(static_cast<std::size_t>(nv));
  w_axis_.resize(static_cast<std::size_t>(nw));
  w_cos_.resize(static_cast<std::size_t>(nw));
  w_sin_.resize(static_cast<std::size_t>(nw));
  const int steps = config_.steps();
  poses_.resize(static_cast<std::size_t>(steps > 0 && steps < 100000 ? steps : 1));
  arc_.resize(static_cast<std::size_t>(nw) * 3 * poses_.size());
  arc_straight_.resize(static_cast<std::size_t>(nw));
  best_.reserve(poses_.size());
  raw_.resize(static_cast<std::size_t>(n) * 4);
  cand_v_.resize(static_cast<std::size_t>(n));
  cand_w_.resize(static_cast<std::size_t>(n));
  ok_.resize(static_cast<std::size_t>(n));
}

void Dwa::candidate_table(std::vector<double>* out) const {
  out->assign(static_cast<std::size_t>(last_n_) * 7, 0.0);
  for (int c = 0; c < last_n_; ++c) {
    double* r = out->data() + 7 * c;
    r[0] = cand_v_[c];
    r[1] = cand_w_[c];
    r[2] = ok_[c];
    for (int j = 0; j < 4; ++j)
      r[3 + j] = (ok_[c] && active_[j] && sum_s_[j] > 0.0) ? raw_[c * 4 + j] / sum_s_[j] : 0.0;
  }
}

double Dwa::adaptive_k2(double v, double w, double w_dl, double w_do, double k2_min, double k2_max) {
  const double num = (std::fabs(v) + std::fabs(w)) * w_dl;
  if (!(w_do > 1e-9)) return num > 0.0 ? k2_max : k2_min;
  const double k2 = num / w_do;
  return clampd(finite(k2) ? k2 : k2_max, k2_min, k2_max);
}

void Dwa::note_fallback(int c) {
  const double t = clearance_.last_contact_time(), cl = clearance_.last_contact_clearance();
  if (fallback_ < 0 || t > fallback_time_ + 1e-9 || (t > fallback_time_ - 1e-9 && cl > fallback_clearance_)) {
    fallback_ = c;
    fallback_time_ = t;
    fallback_clearance_ = cl;
  }
}

namespace {
// The inputs step() accepts: finite state, goal, path and discs, a non-empty grid, consistent sizes.
bool valid_step_inputs(const UnicycleState& s, Point2 goal, const Grid& grid, const Point2* path, int path_size,
                       const MovingDisc* discs, int disc_count) {
  if (!finite(s.x) || !finite(s.y) || !finite(s.theta) || !finite(s.v) || !finite(s.w) || !finite(goal.x) ||
      !finite(goal.y) || grid.empty() || path_size < 0 || disc_count < 0 || (path_size > 0 && path == nullptr) ||
      (disc_count > 0 && discs == nullptr))
    return false;
  for (int i = 0; i < path_size; ++i)
    if (!finite(path[i].x) || !finite(path[i].y)) return false;
  for (int i = 0; i < disc_count; ++i) {
    const MovingDisc& d = discs[i];
    if (!finite(d.x) || !finite(d.y) || !finite(d.vx) || !finite(d.vy) || !finite(d.radius) || d.radius < 0.0)
      return false;
  }
  return true;
}

// Braking (goal reached, or no admissible candidate): full deceleration ALONG THE CURRENT ARC. The last command
// was admissible, i.e. the robot can stop on its arc before any contact (Fox et al. 1997), so scaling v and w
// together (same curvature w / v) keeps that guarantee; braking w to 0 independently (as before) straightens the
// path and can run the robot into the obstacle it was turning around. Turning in place (v = 0): w brakes at the
// yaw acceleration limit.
void brake_command(const UnicycleState& s, const DwaLimits& L, const VelocityWindow& win, double dt, DwaCommand* c) {
  const double v = s.v > 0 ? std::max(0.0, s.v - L.max_accel * dt) : std::min(0.0, s.v + L.max_accel * dt);
  double w;
  if (std::fabs(s.v) > 1e-12)
    w = s.w * (v / s.v);
  else
    w = s.w > 0 ? std::max(0.0, s.w - L.max_yaw_accel * dt) : std::min(0.0, s.w + L.max_yaw_accel * dt);
  c->v = clampd(v, win.v_min, win.v_max);
  c->w = clampd(w, win.w_min, win.w_max);
}

// The plain DWA's carrot: the path vertex `lookahead` metres along the path from the robot's projection.
int carrot_index(const Point2* path, int path_size, Point2 pos, double lookahead) {
  int seg = 0;
  distance_to_polyline(pos, path, path_size, &seg);
  int i = seg + 1 < path_size ? seg + 1 : path_size - 1;
  // distance from the robot's projection to the next vertex counts toward the lookahead
  double left = lookahead - std::hypot(path[i].x - pos.x, path[i].y - pos.y);
  while (left > 0.0 && i + 1 < path_size) {
    left -= std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
    ++i;
  }
  return i;
}
}  // namespace

Status Dwa::step(const UnicycleState& s, Point2 goal, const Grid& grid, const Point2* path, int path_size,
                 const MovingDisc* discs, int disc_count, DwaCommand* out) {
  if (out == nullptr || !config_.validate().ok()) return Status::InvalidArgument;
  *out = DwaCommand();
  if (!valid_step_inputs(s, goal, grid, path, path_size, discs, disc_count)) return Status::InvalidArgument;
  // 1. Distance field of the static map (recomputed only when the grid content changes).
  if (!field_.matches(grid, config_.unknown_is_free)) field_.compute(grid, config_.unknown_is_free);
  if (!exact_.matches(grid, config_.unknown_is_free)) exact_.compute(grid, config_.unknown_is_free);
  const double dt = config_.dt;
  const VelocityWindow win = dynamic_window(s, config_.limits, dt);

  // 2. Heading target: the dynamic sub-goal (optimised), a carrot lookahead metres along the path (plain), or the goal.
  CriticContext ctx;
  ctx.state = s;
  ctx.goal = goal;
  ctx.heading_target = goal;
  ctx.field = &field_;
  ctx.grid = &grid;
  ctx.path = path;
  ctx.path_size = path_size;
  ctx.discs = discs;
  ctx.disc_count = disc_count;
  ctx.config = &config_;
  ctx.exact = &exact_;
  const Point2 pos{s.x, s.y};
  if (path_size >= 1) {
    if (optimized_) {
      int sg = 0;
      ctx.heading_target = select_subgoal(path, path_size, pos, grid, field_, config_.robot_radius, config_.lookahead,
                                           config_.unknown_is_free, &sg, &exact_);
      out->subgoal_index = sg + 1;
    } else {
      out->subgoal_index = carrot_index(path, path_size, pos, config_.lookahead);
      ctx.heading_target = path[out->subgoal_index];
    }
  }
  out->heading_target = ctx.heading_target;

  // 3. w_do: robot centre to the nearest obstacle surface (static field, moving discs); w_dl: start to goal.
  double w_do = field_.clearance(pos);
  for (int i = 0; i < disc_count; ++i)
    w_do = std::min(w_do, std::hypot(discs[i].x - s.x, discs[i].y - s.y) - discs[i].radius);
  w_do = std::max(0.0, w_do);
  out->obstacle_distance = w_do;
  const Point2 start = path_size >= 1 ? path[0] : pos;
  const double w_dl = std::hypot(goal.x - start.x, goal.y - start.y);
  out->k2 = optimized_ ? adaptive_k2(s.v, s.w, w_dl, w_do, config_.k2_min, config_.k2_max) : config_.weights.clearance;

  if (std::hypot(goal.x - s.x, goal.y - s.y) <= config_.goal_tolerance) {
    out->goal_reached = true;
    out->feasible = true;
    brake_command(s, config_.limits, win, dt, out);
    best_.clear();
    last_n_ = 0;  // no candidates this cycle
    return Status::Success;
  }

  // 4. Prepare the critics once for this cycle.
  heading_.weight = config_.weights.heading;
  clearance_.weight = out->k2;
  velocity_.weight = config_.weights.velocity;
  velocity_.use_reversal_cost = optimized_;  // plain DWA: the textbook velocity term
  path_.weight = config_.weights.path;
  for (int j = 0; j < 3; ++j) active_[j] = critics_[j]->prepare(ctx);
  active_[3] = optimized_ && critics_[3]->prepare(ctx);  // plain DWA has no path critic (nor its prepare cost)

  // 5. Sample, roll out and score every candidate; 6. pick the best (or the fallback, or brake).
  score_candidates(s, win, out);
  int best = -1;
  if (out->scored > 0) {
    best = best_candidate(&out->score);
    out->feasible = true;
  } else if (config_.disc_fallback && fallback_ >= 0) {
    // Every candidate leads to a predicted disc contact, and braking waits for a disc that keeps coming: drive
    // the one whose contact comes latest (it passed the static rule, so the robot can still stop on its arc).
    best = fallback_;
  }
  if (best < 0) {
    brake_command(s, config_.limits, win, dt, out);
    best_.clear();
    return Status::Success;
  }
  out->v = cand_v_[best];
  out->w = cand_w_[best];
  best_.resize(poses_.size());
  rollout(s, out->v, out->w, dt, config_.steps(), best_.data());
  return Status::Success;
}

void Dwa::score_candidates(const UnicycleState& s, const VelocityWindow& win, DwaCommand* out) {
  // Evenly spaced samples plus 0 and the current command on each axis; no allocation in this loop.
  const double dt = config_.dt;
  const int steps = config_.steps();
  const int nv = window_samples(win.v_min, win.v_max, config_.v_samples, s.v, v_axis_.data());
  const int nw = window_samples(win.w_min, win.w_max, config_.w_samples, s.w, w_axis_.data());
  bool active[4];
  double bound[4], sum_s[4];
  for (int j = 0; j < 4; ++j) {
    active[j] = active_[j];
    bound[j] = active[j] ? critics_[j]->cost_bound() : 0.0;
    sum_s[j] = 0.0;
  }
  int scored = 0;
  fallback_ = -1;
  const double c0 = std::cos(s.theta), s0 = std::sin(s.theta);  // shared by every rollout of this cycle
  const std::size_t arc_stride = 3 * static_cast<std::size_t>(steps);
  auto arc_table = [&](int iw) {
    double* base = arc_.data() + static_cast<std::size_t>(iw) * arc_stride;
    return ArcTable{base, base + steps, base + 2 * steps, arc_straight_[static_cast<std::size_t>(iw)] != 0};
  };
  for (int iw = 0; iw < nw; ++iw) {
    w_cos_[iw] = std::cos(w_axis_[iw] * dt);
    w_sin_[iw] = std::sin(w_axis_[iw] * dt);
    ArcTable t = arc_table(iw);
    fill_arc_table(s, c0, s0, w_axis_[iw], w_cos_[iw], w_sin_[iw], dt, steps, &t);
    arc_straight_[static_cast<std::size_t>(iw)] = t.straight ? 1 : 0;
  }
  for (int iv = 0; iv < nv; ++iv) {
    const double v = v_axis_[iv];
    for (int iw = 0; iw < nw; ++iw) {
      const int c = iv * nw + iw;
      const double w = w_axis_[iw];
      cand_v_[c] = v;
      cand_w_[c] = w;
      ok_[c] = 0;
      rollout_tabled(s, v, w, dt, steps, arc_table(iw), poses_.data());  // = rollout_rotated(), per w tabled
      TrajectoryView tv{v, w, dt, poses_.data(), steps};
      bool rejected = false;
      for (int j = 0; j < 4; ++j) {
        if (!active[j]) {
          raw_[c * 4 + j] = 0.0;
          continue;
        }
        const double cost = critics_[j]->score(tv);
        if (cost < 0.0 || !finite(cost)) {
          tally_rejection(j, c, out);
          rejected = true;
          break;
        }
        raw_[c * 4 + j] = cost;
      }
      if (rejected) continue;
      ok_[c] = 1;
      ++scored;
      for (int j = 0; j < 4; ++j) {
        if (!active[j]) continue;
        const double sc = std::max(0.0, bound[j] - raw_[c * 4 + j]);  // the paper's score (higher is better)
        raw_[c * 4 + j] = sc;
        sum_s[j] += sc;
      }
    }
  }
  out->candidates = nv * nw;
  out->scored = scored;
  last_n_ = nv * nw;
  for (int j = 0; j < 4; ++j) sum_s_[j] = sum_s[j];
}

void Dwa::tally_rejection(int j, int c, DwaCommand* out) {
  const char* why = critics_[j]->reject_reason();
  int r = 0;
  while (r < out->n_reasons && out->rejections[r].reason != why) ++r;
  if (r == out->n_reasons && r < DwaCommand::kMaxReasons) out->rejections[out->n_reasons++] = RejectTally{why, 0};
  if (r < DwaCommand::kMaxReasons) ++out->rejections[r].count;
  if (critics_[j] == &clearance_ && clearance_.last_rejection_braked()) note_fallback(c);
}

int Dwa::best_candidate(double* best_g) const {
  // Normalise each critic over the admissible set, n = s / sum(s) (the paper's r; Fox et al. 1997), weight, and
  // pick the largest g = sum_k weight_k n_k.
  *best_g = -1.0;
  int best = -1;
  for (int c = 0; c < last_n_; ++c) {
    if (!ok_[c]) continue;
    double g = 0.0;
    for (int j = 0; j < 4; ++j)
      if (active_[j] && sum_s_[j] > 0.0) g += critics_[j]->weight * raw_[c * 4 + j] / sum_s_[j];
    if (g > *best_g) {
      *best_g = g;
      best = c;
    }
  }
  return best;
}

}  // namespace gridnav
