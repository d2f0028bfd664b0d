#pragma once
/// \file dwa.hpp
/// Dynamic Window Approach (Fox, Burgard & Thrun 1997) and the optimised DWA of the paper
/// "Optimized Dynamic Window Algorithm for Intelligent Robot Path Planning", split as nav2's DWB is:
/// kinematic limits, a dynamic window + velocity sampler, a pure rollout, and critics with one small
/// interface (prepare once per cycle, score per candidate; a negative score rejects with a reason).
/// Critics return COSTS c >= 0 (lower is better, DWB's convention) and an upper bound B of their cost this
/// cycle; the planner turns them into the paper's scores s = B - c (higher is better), normalises each
/// critic over the admissible candidate set, n_i = s_i / sum_j s_j (the normalisation r of the paper's
/// g, as Fox et al. 1997 normalise each component), and picks the largest g_i = sum_k weight_k n_ki.

#include <cstdint>
#include <vector>

#include "gridnav/distance_field.hpp"
#include "gridnav/exact_clearance.hpp"
#include "gridnav/grid.hpp"
#include "gridnav/status.hpp"

namespace gridnav {

/// Unicycle state: position (m), heading (rad), linear speed (m/s), yaw rate (rad/s).
struct UnicycleState {
  double x = 0.0;      ///< metres
  double y = 0.0;      ///< metres
  double theta = 0.0;  ///< radians, world frame
  double v = 0.0;      ///< linear speed, m/s
  double w = 0.0;      ///< yaw rate, rad/s (positive = counter-clockwise)
};

/// Pose on a rollout: position (m) and heading (rad).
struct Pose2 {
  double x = 0.0;      ///< metres
  double y = 0.0;      ///< metres
  double theta = 0.0;  ///< radians
};

/// A moving disc obstacle with constant velocity (predicted linearly along the rollout).
struct MovingDisc {
  double x = 0.0;       ///< centre, metres
  double y = 0.0;       ///< centre, metres
  double vx = 0.0;      ///< velocity, m/s
  double vy = 0.0;      ///< velocity, m/s
  double radius = 0.0;  ///< metres
};

/// Kinematic limits of the robot (speeds and accelerations).
struct DwaLimits {
  double max_speed = 0.3;                      ///< m/s (paper: not given)
  double min_speed = 0.0;                      ///< m/s (negative allows reversing)
  double max_yaw_rate = 1.0;                   ///< rad/s, symmetric
  double max_accel = 0.2;                      ///< m/s^2 (paper: a_v = 0.2 m/s^2)
  double max_yaw_accel = 20.0;                 ///< rad/s^2 (paper: a_w = 20, its table says rad; read as 20 rad/s^2)
  /// Success when all values are finite, speeds, accelerations and max_yaw_rate positive, min_speed <= max_speed;
  /// otherwise InvalidArgument naming the first failing field ("limits.max_accel").
  Validation validate() const;
  bool is_valid() const { return validate().ok(); }  ///< validate().ok()
};

/// Critic weights k1..k4 of the paper's g = (k1 heading + k2 clearance + k3 velocity + k4 dynamic) / r.
struct DwaWeights {
  double heading = 0.05;    ///< k1
  double clearance = 0.2;   ///< k2 (constant in plain DWA; the adaptive k2 is clamped to [k2_min, k2_max])
  double velocity = 0.2;    ///< k3
  double path = 0.1;        ///< k4, the five-point "dynamic" path-distance term (optimised DWA only)
};

/// Every parameter of the local planner.
struct DwaConfig {
  DwaLimits limits;             ///< speeds and accelerations
  /// Evenly spaced linear speed samples across the window (window_samples adds 0 and the current v). Odd, so that
  /// the centre of an unclamped window, the current v, is one of them: 5 x 21 = 105 candidates in steady state.
  /// With the default a_v dt = 0.02 m/s the window is 0.04 m/s wide and 5 samples are 1 cm/s apart
  /// (PythonRobotics' v_resolution); 19 (2.2 mm/s apart) gave the same runs at 3.3x the cost (docs/dwa.md).
  int v_samples = 5;
  /// Evenly spaced yaw rate samples across the window (window_samples adds 0 and the current w). Odd, so that
  /// w = 0 is one of them on a symmetric window (the default limits' window is always [-1, 1] rad/s).
  int w_samples = 21;
  double dt = 0.1;              ///< control period and rollout step, seconds (paper: 0.1 s)
  double predict_time = 3.0;    ///< rollout horizon, seconds
  double robot_radius = 0.2;    ///< metres (disc robot)
  double goal_tolerance = 0.3;  ///< metres: goal reached when the centre is this close
  DwaWeights weights;           ///< k1..k4
  double k2_min = 0.2;          ///< lower clamp of the adaptive k2 (= the paper's constant k2)
  double k2_max = 0.3;          ///< upper clamp of the adaptive k2 (bounded as w_do -> 0; 1.0 stalled, docs/dwa.md)
  double clearance_cap = 0.3;   ///< metres: clearance beyond this scores as this (obstacles far away do not matter)
  double yaw_rate_share = 0.0;  ///< share of |w| / max_yaw_rate in the velocity cost (rest: (v_max - v) / v_range)
  /// Share of |w - w_t| / (2 max_yaw_rate) added to the velocity cost of a candidate that reverses the turning
  /// direction of the current yaw rate w_t (w w_t < 0): a soft, stateless form of DWB's oscillation critic,
  /// against chattering (issue 11; not in the paper, docs/dwa.md). Optimised DWA only, as weights.path: the plain
  /// DWA stays the textbook baseline. yaw_rate_share + yaw_reversal_share <= 1.
  double yaw_reversal_share = 0.1;
  double lookahead = 3.0;       ///< metres: sub-goal search radius along the global path
  bool unknown_is_free = false; ///< treat unknown cells as free for clearance
  /// Collision decisions also cover the arc between consecutive rollout poses, not only the poses (the braking
  /// robot's poses fall between them): clearance is 1-Lipschitz along the arc, so a segment whose end clearances
  /// c_a, c_b satisfy (c_a + c_b - L) / 2 > 0 (L = |v| dt, plus the disc's speed times dt for discs) is clear;
  /// other segments are bisected (exact to 1 um). A contact between poses k - 1 and k counts as one at pose k.
  bool swept_collision = true;
  /// Seconds from now for which the robot's braked stop must stay clear of every predicted moving disc (an
  /// inevitable-collision-state test, Fraichard & Asama 2004, with braking as the evasive manoeuvre): a candidate
  /// whose rollout meets a disc anywhere, or a static obstacle beyond the braking distance, is admissible only
  /// when one dt of (v, w) followed by full deceleration along its arc, then standing, keeps clear of the discs'
  /// predicted positions up to this time. 0 disables the test: Fox et al.'s rule for discs too (a disc contact
  /// within the braking distance rejects, a later one is admissible with zero clearance).
  double disc_stop_horizon = 2.0;
  /// With disc_stop_horizon > 0, when no candidate is admissible: drive the candidate that passes the static
  /// rule and whose first predicted disc contact (of its rollout or of its braked stop, whichever is later) is
  /// latest, instead of braking along the current arc (which waits for a disc that keeps coming).
  bool disc_fallback = true;
  /// Success when the limits are valid and every other value is finite and in range; otherwise
  /// InvalidArgument naming the first failing field ("weights.heading", "v_samples", ...).
  Validation validate() const;
  bool is_valid() const { return validate().ok(); }  ///< validate().ok()
  int steps() const;  ///< rollout steps = round(predict_time / dt), at least 1
};

/// The dynamic window: velocities reachable within one dt, intersected with the speed limits.
struct VelocityWindow {
  double v_min = 0.0;  ///< m/s
  double v_max = 0.0;  ///< m/s
  double w_min = 0.0;  ///< rad/s
  double w_max = 0.0;  ///< rad/s
};

/// v in [v_t - a_v dt, v_t + a_v dt], w in [w_t - a_w dt, w_t + a_w dt], each clamped into the limits.
VelocityWindow dynamic_window(const UnicycleState& s, const DwaLimits& limits, double dt);

/// The i-th of n evenly spaced samples over [lo, hi] (the midpoint when n == 1): lo and hi exactly at the ends,
/// and mirror-symmetric about the midpoint (on [-1, 1] the samples are exactly -0.1 and 0.1, not
/// 0.10000000000000009 and -0.09999999999999998 as lo + (hi - lo) i / (n - 1) gives them).
inline double window_sample(double lo, double hi, int i, int n) {
  if (n <= 1) return 0.5 * (lo + hi);
  if (i <= 0) return lo;
  if (i >= n - 1) return hi;
  const double v = 0.5 * (lo + hi) + 0.5 * (hi - lo) * static_cast<double>(2 * i - (n - 1)) / static_cast<double>(n - 1);
  return v < lo ? lo : (v > hi ? hi : v);
}

/// At most this many values window_samples() adds to the n evenly spaced ones (0 and the current command).
constexpr int kMaxExtraSamples = 2;
/// A grid sample closer than this (times max(1, hi - lo)) to 0 or to the current command is replaced by it.
constexpr double kSampleSnap = 1e-9;

/// Velocity samples of one axis of the dynamic window (the velocity iterator of DWB's trajectory generator,
/// which adds 0 between the negative and positive samples, plus the current command):
/// 1. n evenly spaced values over [lo, hi], both ends included (the midpoint when n == 1; one value when
///    lo == hi);
/// 2. 0, when lo <= 0 <= hi, so that driving straight (w = 0) or stopping (v = 0) is always a candidate;
/// 3. `current`, the command being executed, when lo <= current <= hi, so that "keep doing what you do" is
///    always a candidate (without it the robot alternates between the two samples around its command).
/// A value of step 1 within kSampleSnap of 0 or `current` is replaced by it, otherwise 0 / `current` is
/// inserted. Ascending order. Writes at most n + kMaxExtraSamples values to `out`, returns their number.
int window_samples(double lo, double hi, int n, double current, double* out);

/// Pure rollout with exact arc integration at constant (v, w): writes the poses at t = dt, 2 dt, ..., steps dt
/// (theta is not wrapped: theta_k = theta_0 + w k dt).
void rollout(const UnicycleState& s, double v, double w, double dt, int steps, Pose2* out);

/// Distance (m) from p to the polyline path[0..n) (n >= 1); also its closest segment index if seg != nullptr.
double distance_to_polyline(Point2 p, const Point2* path, int n, int* seg = nullptr);

/// Dynamic sub-goal (paper, third enhancement). The candidate nodes h are points of the global path ahead
/// of the robot's closest point: every vertex ahead and, between vertices, points every half cell (so long
/// 24-neighbour moves and sparse paths still offer nodes), up to lookahead_m from `pos`. A node is
/// passable when the straight segment from `pos` to it keeps robot_radius_m clearance (clearance_hybrid,
/// `field` must be of `grid`). Each passable node scores u(h) = 1 - n1(h) / n2 (n1 = path length from h to the goal, n2 = the
/// largest n1 among the candidates), and the best u, i.e. the passable node nearest the goal along the path,
/// is returned; *segment receives its segment index. Without a passable node the vertex after the closest
/// segment is returned. n must be >= 1. `exact` (optional, computed from `grid`) makes the exact clearance
/// tests near obstacles O(answer) instead of a window scan; the result is the same.
Point2 select_subgoal(const Point2* path, int n, Point2 pos, const Grid& grid, const DistanceField& field,
                      double robot_radius_m, double lookahead_m, bool unknown_is_free = false, int* segment = nullptr,
                      const ExactClearance* exact = nullptr);

/// A candidate trajectory handed to the critics.
struct TrajectoryView {
  double v = 0.0;                ///< sampled linear speed, m/s
  double w = 0.0;                ///< sampled yaw rate, rad/s
  double dt = 0.1;               ///< step between poses, s (pose i is at time (i + 1) dt)
  const Pose2* poses = nullptr;  ///< rollout poses
  int size = 0;                  ///< number of poses
};

/// What every critic sees once per control cycle.
struct CriticContext {
  UnicycleState state;                 ///< current robot state
  Point2 goal;                         ///< final goal, metres
  Point2 heading_target;               ///< point the heading critic aims at (goal or sub-goal), metres
  const DistanceField* field = nullptr;///< distance field of the known static map
  const Point2* path = nullptr;        ///< global path polyline (metres) or nullptr
  int path_size = 0;                   ///< vertices in path
  const MovingDisc* discs = nullptr;   ///< moving obstacles or nullptr
  int disc_count = 0;                  ///< number of discs
  const DwaConfig* config = nullptr;   ///< planner parameters
  const Grid* grid = nullptr;          ///< the known static map (its border counts as an obstacle)
  const ExactClearance* exact = nullptr;  ///< run lengths of `grid` for exact clearance (nullptr: window scan)
};

/// One small critic interface (DWB): prepare once per cycle, score each candidate; a negative score
/// rejects the candidate and reject_reason() names why.
class TrajectoryCritic {
 public:
  virtual ~TrajectoryCritic() = default;
  virtual const char* name() const = 0;                   ///< short name ("heading", ...)
  virtual bool prepare(const CriticContext& ctx) = 0;     ///< once per cycle; false = critic inactive this cycle
  virtual double score(const TrajectoryView& t) = 0;      ///< cost >= 0, or < 0 to reject
  virtual const char* reject_reason() const { return name(); }  ///< reason of the last rejection
  virtual double cost_bound() const = 0;                  ///< upper bound B of score()'s cost this cycle
  double weight = 1.0;                                    ///< weight applied after normalisation
};

/// Heading (paper's difference(x, y)): |angle between the end pose's heading and the direction from the
/// end point to the heading target|, radians.
class HeadingCritic : public TrajectoryCritic {
 public:
  const char* name() const override { return "heading"; }
  bool prepare(const CriticContext& ctx) override;
  double score(const TrajectoryView& t) override;
  double cost_bound() const override { return 3.14159265358979323846; }  ///< pi
 private:
  Point2 target_{};
};

/// Clearance (paper's minimum(x, y)): clearance_cap - min(clearance, clearance_cap) over the rollout, where
/// clearance is the distance of the robot's disc to the static map, the map border, and every moving disc at
/// its predicted position at that pose's time. A pose in contact rejects the candidate when the robot could
/// not brake before it (Fox et al.'s admissibility: travelled arc <= v^2 / (2 a_v) + |v| dt); later
/// contacts score the full cap. Two tests follow the poses' (config fields): the arc between poses
/// (swept_collision: a contact there counts as one at the later pose), and, against moving discs, the braked
/// stop (disc_stop_horizon: a rollout that meets a disc, or the static map beyond the braking distance, is
/// admissible only if braking keeps clear of every predicted disc up to that time).
/// Exact below the cap: the score and every collision decision are those of the exact point-to-square geometry
/// (tests/cpp/test_dwa.cpp compares it pose by pose with clearance_exact). Per pose the distance field gives
/// rigorous bounds (distance_lower_bound / distance_upper_bound); the exact distance (ExactClearance, or
/// clearance_exact's window scan without it) is computed only where it decides something: a pose whose lower
/// bound is <= 0 (contact?), and, for the minimum, the poses whose lower bound is below the best value known
/// (branch and bound). Poses are skipped where a 1-Lipschitz bound proves them irrelevant: consecutive poses are
/// at most |v| dt apart (chord <= arc), and a disc's clearance changes by at most (|v| + |v_disc|) dt per pose.
class ClearanceCritic : public TrajectoryCritic {
 public:
  const char* name() const override { return "clearance"; }
  bool prepare(const CriticContext& ctx) override;
  /// pose_score() (the poses), then the arc between poses (config.swept_collision) and the braked-stop test
  /// against discs (config.disc_stop_horizon).
  double score(const TrajectoryView& t) override;
  const char* reject_reason() const override { return reason_; }
  double cost_bound() const override { return ctx_.config ? ctx_.config->clearance_cap : 1.0; }  ///< clearance_cap
  /// Clearance (m) of the robot disc at pose p at time t_s (negative = overlap).
  double clearance_at(double x, double y, double t_s) const;
  /// True when the last score() rejected by the braked-stop test against discs (config.disc_stop_horizon);
  /// then last_contact_time() (s) is the later first disc contact of the rollout and of the braked stop, and
  /// last_contact_clearance() (m, <= 0) the clearance then: the Dwa's fallback prefers late, shallow contacts.
  bool last_rejection_braked() const { return braked_reject_; }
  double last_contact_time() const { return contact_time_; }            ///< seconds, see last_rejection_braked()
  double last_contact_clearance() const { return contact_clearance_; }  ///< metres, see last_rejection_braked()
  /// First time step j (at (j + 1) dt) at which the braked stop of candidate t (brake_step >= 1 steps of (v, w),
  /// then full deceleration a_v along its arc, then standing) meets a predicted disc, up to
  /// config.disc_stop_horizon (between steps: the 1-Lipschitz bound with L = (robot speed + disc speed) dt); -1
  /// when it stays clear. *clearance receives the clearance at that step. Discs as prepared (the near ones).
  int braked_disc_contact(const TrajectoryView& t, int brake_step, double* clearance) const;
  /// First pose k <= k_end such that the arc between pose k - 1 (the robot's state for k = 0) and pose k touches
  /// the static map (and, with discs, a predicted disc), decided with the Lipschitz bound and bisection; -1 when
  /// none. *is_static says which obstacle (the static one on ties). Works from the last pose_score()'s lower
  /// bounds where they prove a segment clear (the same result as from the exact values, which it computes elsewhere).
  int swept_contact(const TrajectoryView& t, int k_end, bool discs, bool* is_static) const;
 private:
  double pose_score(const TrajectoryView& t);  // the clearance cost decided at the rollout poses (see the class)
  // min(static, discs at tau when `discs`) at time tau (s) along the candidate's arc; *is_static: which is lower
  double clearance_on_arc(const TrajectoryView& t, double tau, bool discs, bool* is_static) const;
  int contact_k_ = -1;          // pose_score(): first pose in contact that did not reject (-1: none)
  int static_k_ = -1;           // first pose in contact with the static map (beyond the braking distance), -1: none
  bool contact_disc_ = false;   // pose_score(): a disc was in contact at a pose (decided by the braked-stop test)
  bool braked_reject_ = false;
  double contact_time_ = 0.0, contact_clearance_ = 0.0;
  double now_static_ = 0.0;     // static clearance of the robot's current position
  double now_disc_ = 1e300;     // clearance of the robot's current position to the near discs now
  double disc_speed_max_ = 0.0; // fastest near disc, m/s
  CriticContext ctx_{};
  bool axis_aligned_ = true;
  double ox_ = 0.0, oy_ = 0.0, inv_res_ = 1.0;
  /// Static clearance (m) of the robot's disc at (x, y) (negative = overlap, -radius outside the map): exact
  /// where it is below clearance_cap, a lower bound that is at least clearance_cap elsewhere.
  double static_clearance(double x, double y) const;
  /// Bounds of static_clearance() at one pose from the distance field alone (lo <= value <= hi; exact: lo is
  /// the value), with what exact_static() needs to compute the value.
  struct StaticBounds {
    double lo = 0.0, hi = 0.0;  ///< metres, robot clearance
    double qx = 0.0, qy = 0.0;  ///< continuous cell coordinates of the pose
    double upper = 1e300;       ///< upper bound of the distance to the nearest blocked square, metres
    bool exact = false;         ///< lo == hi == static_clearance()
    /// pose_score() evaluated this pose for the candidate of this stamp (== stamp_): then lo, capped at
    /// clearance_cap, is a lower bound of static_clearance() there, which swept_contact() reuses.
    unsigned stamp = 0;
  };
  void static_bounds(double x, double y, StaticBounds* b) const;
  /// min(static_clearance(), below) at the pose of b, exactly (the exact query's scan narrows with `below`).
  double exact_static(const StaticBounds& b, double below) const;
  static constexpr double kContactProbe = 1e-6;  ///< m: contact queries are capped just above 0
  std::vector<MovingDisc> near_;  // discs that can reach the rollout's neighbourhood this cycle
  std::vector<int> disc_next_;    // per near disc: next pose index whose clearance must be computed
  std::vector<StaticBounds> bounds_;  // per pose of the candidate being scored (sized in prepare)
  unsigned stamp_ = 0;  // per pose_score(): bounds_[k] describes the candidate being scored when its stamp is this
  std::vector<int> open_;             // poses whose static clearance is still only bounded

  std::vector<double> near_speed_;    // |velocity| of each near disc, m/s
  const double* field_ = nullptr;     // this cycle's constants of static_bounds()
  int grid_width_ = 0;
  double width_m_ = 0.0, height_m_ = 0.0, res_ = 1.0, radius_ = 0.0, exact_within_ = 0.0;  // (cells, cells, m, m, m)
  bool exact_first_ = false;  // coarse cells: static_bounds() returns the exact value at once
  const char* reason_ = "collision";
  bool last_static_ = true;
};

/// Velocity (paper's speed(x, y)): (1 - s - c) (v_max - v) / (v_max - v_min) + s |w| / w_max, plus
/// c |w - w_t| / (2 w_max) when w reverses the current turning direction (w w_t < 0); s = yaw_rate_share,
/// c = yaw_reversal_share, w_t the current yaw rate (the bound stays 1).
class VelocityCritic : public TrajectoryCritic {
 public:
  bool use_reversal_cost = true;  ///< apply config.yaw_reversal_share (the Dwa sets it: optimised DWA only)
  const char* name() const override { return "velocity"; }
  bool prepare(const CriticContext& ctx) override;
  double score(const TrajectoryView& t) override;
  double cost_bound() const override { return 1.0; }  ///< 1
 private:
  DwaLimits limits_{};
  double share_ = 0.25;
  double reversal_share_ = 0.0;
  double w_now_ = 0.0;
};

/// Path distance (paper's dynamic(x, y)): omega = (l1 + ... + l5) / 5, the mean distance from five
/// equidistant rollout poses (t = T/5, 2T/5, ..., T) to the closest point of the global path polyline
/// AHEAD of the robot (from its projection on the closest segment to the goal; the part already travelled
/// does not count, so driving back along the path is penalised). prepare() drops collinear vertices, keeps only
/// the segments that can be closest (exact pruning) and sorts them by distance from the robot; score() stops
/// once a segment's distance from the robot minus the pose's distance from the robot exceeds the best
/// distance found (no farther segment can be closer: exact).
class PathDistanceCritic : public TrajectoryCritic {
 public:
  const char* name() const override { return "path"; }
  bool prepare(const CriticContext& ctx) override;
  double score(const TrajectoryView& t) override;
  double cost_bound() const override { return bound_; }  ///< D0 + R: robot-to-path distance + rollout reach
 private:
  double bound_ = 1.0;
  std::vector<Point2> local_;   // pruned polyline pieces as segment pairs (a0, b0, a1, b1, ...), nearest first
  std::vector<double> seg_d_;   // distance of each local_ segment from the robot, ascending
  std::vector<int> order_;      // sort scratch
  std::vector<Point2> ahead_;   // path from the robot's projection to the goal (buffer reused per cycle)
  Point2 robot_{};
  void sort_by_distance(Point2 pos);  // orders local_ by distance from pos, fills seg_d_
};

/// Tally of rejected candidates for one reason.
struct RejectTally {
  const char* reason = "";  ///< e.g. "collision_static", "collision_moving"
  int count = 0;            ///< candidates rejected for this reason this cycle
};

/// Output of one control cycle.
struct DwaCommand {
  double v = 0.0;                  ///< commanded linear speed, m/s
  double w = 0.0;                  ///< commanded yaw rate, rad/s
  bool feasible = false;           ///< false when every candidate was rejected (v, w then brake, or disc_fallback's)
  bool goal_reached = false;       ///< the robot is within goal_tolerance of the goal (v, w brake)
  int candidates = 0;              ///< velocity pairs sampled
  int scored = 0;                  ///< candidates that no critic rejected
  double score = 0.0;              ///< g = sum_k weight_k n_k of the chosen candidate (higher is better)
  double k2 = 0.0;                 ///< clearance weight used this cycle
  double obstacle_distance = 0.0;  ///< w_do: robot centre to the nearest obstacle surface, m
  Point2 heading_target{};         ///< point the heading critic aimed at, m
  int subgoal_index = -1;          ///< path vertex ending the sub-goal's segment (-1 without a path)
  static constexpr int kMaxReasons = 4;  ///< distinct rejection reasons kept
  RejectTally rejections[kMaxReasons];   ///< rejection tallies (first n_reasons valid)
  int n_reasons = 0;                     ///< valid entries in rejections
};

/// The DWA planner object: owns its critics and every buffer (nothing allocated per candidate).
class Dwa {
 public:
  /// optimized = true: heading + clearance + velocity + path distance, adaptive k2, dynamic sub-goal.
  /// optimized = false: heading + clearance + velocity with constant k2; heading to a carrot on the
  /// path lookahead metres ahead of the closest point when a path is given, else to the goal.
  explicit Dwa(const DwaConfig& config = DwaConfig(), bool optimized = true);

  /// One control cycle. InvalidArgument for a bad config, non-finite state/goal, empty grid,
  /// non-finite path/disc values or negative disc radius.
  Status step(const UnicycleState& state, Point2 goal, const Grid& grid, const Point2* path, int path_size,
              const MovingDisc* discs, int disc_count, DwaCommand* out);

  const DwaConfig& config() const { return config_; }           ///< parameters
  bool optimized() const { return optimized_; }                 ///< optimised or plain DWA
  const DistanceField& field() const { return field_; }         ///< cached field of the last grid
  const std::vector<Pose2>& best_trajectory() const { return best_; }  ///< rollout of the last command
  /// Last cycle's candidates: (v, w, admissible, then per critic heading/clearance/velocity/path the
  /// normalised score n = s / sum(s), 0 when inactive or rejected) as rows of 7 values written to `out`.
  void candidate_table(std::vector<double>* out) const;
  /// Adaptive k2 = (v + |w|) * w_dl / w_do clamped to [k2_min, k2_max] (paper, second enhancement).
  static double adaptive_k2(double v, double w, double w_dl, double w_do, double k2_min, double k2_max);

 private:
  DwaConfig config_;
  bool optimized_;
  DistanceField field_;
  ExactClearance exact_;
  HeadingCritic heading_;
  ClearanceCritic clearance_;
  VelocityCritic velocity_;
  PathDistanceCritic path_;
  TrajectoryCritic* critics_[4];
  std::vector<Pose2> poses_, best_;
  std::vector<double> raw_;    // candidates x critics raw costs
  std::vector<double> cand_v_, cand_w_;
  std::vector<double> v_axis_, w_axis_;  // window_samples() of this cycle
  std::vector<double> w_cos_, w_sin_;    // cos / sin of w dt per yaw rate sample
  std::vector<double> arc_;              // per yaw rate sample: the rollout's per-step terms that depend on w only
  std::vector<std::uint8_t> arc_straight_;  // per yaw rate sample: |w dt| < 1e-9 (straight rollout)
  std::vector<std::uint8_t> ok_;
  void note_fallback(int c);   // candidate c was rejected by the braked-stop test: keep it if its contact is latest
  // step()'s parts: sample, roll out and score every candidate (fills cand_*, ok_, raw_, sum_s_, last_n_, the
  // tallies and the fallback); count a rejection by critic j of candidate c; the admissible candidate of largest g.
  void score_candidates(const UnicycleState& s, const VelocityWindow& win, DwaCommand* out);
  void tally_rejection(int j, int c, DwaCommand* out);
  int best_candidate(double* best_g) const;
  int fallback_ = -1;          // candidate for config.disc_fallback (latest disc contact), -1: none
  double fallback_time_ = 0.0, fallback_clearance_ = 0.0;
  double sum_s_[4] = {0, 0, 0, 0};
  bool active_[4] = {false, false, false, false};
  int last_n_ = 0;
};

}  // namespace gridnav
