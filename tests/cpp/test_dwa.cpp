#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gridnav/dwa.hpp"
#include "test_util.hpp"

using namespace gridnav;
using gridnav_test::grid_from_rows;

TEST(Dwa, LimitsValidation) {
  DwaLimits l;
  EXPECT_TRUE(l.is_valid());
  l.max_accel = -1;
  EXPECT_EQ(l.validate().status, Status::InvalidArgument);
  EXPECT_STREQ(l.validate().field, "limits.max_accel");
  EXPECT_STREQ(l.validate().rule, "must be finite and > 0");
  l = DwaLimits();
  l.min_speed = 1.0;
  EXPECT_FALSE(l.is_valid());
  l = DwaLimits();
  l.max_yaw_rate = std::nan("");
  EXPECT_FALSE(l.is_valid());
  DwaConfig c;
  EXPECT_TRUE(c.is_valid());
  c.v_samples = 0;
  EXPECT_FALSE(c.is_valid());
  c = DwaConfig();
  c.k2_min = 2.0;
  EXPECT_FALSE(c.is_valid());
  EXPECT_STREQ(c.validate().field, "k2_min");
  c = DwaConfig();
  c.weights.path = -0.1;
  EXPECT_STREQ(c.validate().field, "weights.path");
  EXPECT_EQ(DwaConfig().steps(), 30);
}

TEST(Dwa, WindowNeverLeavesLimits) {
  DwaLimits l;
  for (double v = -2.0; v <= 2.0; v += 0.05)
    for (double w = -3.0; w <= 3.0; w += 0.1) {
      VelocityWindow win = dynamic_window(UnicycleState{0, 0, 0, v, w}, l, 0.1);
      EXPECT_GE(win.v_min, l.min_speed);
      EXPECT_LE(win.v_max, l.max_speed);
      EXPECT_LE(win.v_min, win.v_max);
      EXPECT_GE(win.w_min, -l.max_yaw_rate);
      EXPECT_LE(win.w_max, l.max_yaw_rate);
      EXPECT_LE(win.w_min, win.w_max);
    }
  VelocityWindow win = dynamic_window(UnicycleState{0, 0, 0, 0.1, 0.0}, l, 0.1);
  EXPECT_NEAR(win.v_min, 0.08, 1e-12);
  EXPECT_NEAR(win.v_max, 0.12, 1e-12);
}

TEST(Dwa, RolloutIsExactArc) {
  std::vector<Pose2> p(10);
  rollout(UnicycleState{1, 2, 0.3, 0, 0}, 0.5, 0.8, 0.1, 10, p.data());
  const double t = 1.0, r = 0.5 / 0.8;
  EXPECT_NEAR(p[9].x, 1 + r * (std::sin(0.3 + 0.8 * t) - std::sin(0.3)), 1e-12);
  EXPECT_NEAR(p[9].y, 2 - r * (std::cos(0.3 + 0.8 * t) - std::cos(0.3)), 1e-12);
  EXPECT_NEAR(p[9].theta, 0.3 + 0.8, 1e-12);
  rollout(UnicycleState{0, 0, 0, 0, 0}, 1.0, 0.0, 0.1, 10, p.data());
  EXPECT_NEAR(p[9].x, 1.0, 1e-12);
  EXPECT_NEAR(p[9].y, 0.0, 1e-12);
}

TEST(Dwa, AdaptiveK2IsClampedAndUsesAbsYawRate) {
  EXPECT_DOUBLE_EQ(Dwa::adaptive_k2(0.0, 0.0, 20, 1.0, 0.2, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(Dwa::adaptive_k2(0.3, 0.0, 20, 0.0, 0.2, 1.0), 1.0);  // w_do -> 0 cannot blow up
  EXPECT_NEAR(Dwa::adaptive_k2(0.01, -0.01, 20, 1.0, 0.2, 1.0), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(Dwa::adaptive_k2(0.01, -0.01, 20, 1.0, 0.2, 1.0), Dwa::adaptive_k2(0.01, 0.01, 20, 1.0, 0.2, 1.0));
}

namespace {
CriticContext context(const Grid& g, const DistanceField& f, const DwaConfig& c) {
  CriticContext ctx;
  ctx.grid = &g;
  ctx.field = &f;
  ctx.config = &c;
  return ctx;
}
}  // namespace

TEST(Critics, HeadingOnSyntheticTrajectories) {
  HeadingCritic h;
  CriticContext ctx;
  ctx.heading_target = {10, 0};
  h.prepare(ctx);
  Pose2 straight[2] = {{1, 0, 0}, {2, 0, 0}};
  Pose2 away[2] = {{1, 0, 3.14159265358979}, {2, 0, 3.14159265358979}};
  Pose2 side[2] = {{1, 0, 0}, {2, 0, 1.5707963267948966}};
  EXPECT_NEAR(h.score({1, 0, 0.1, straight, 2}), 0.0, 1e-12);
  EXPECT_NEAR(h.score({1, 0, 0.1, away, 2}), 3.14159265358979, 1e-9);
  EXPECT_NEAR(h.score({1, 0, 0.1, side, 2}), 1.5707963267948966, 1e-12);
  Pose2 on_target[1] = {{10, 0, 2.0}};
  EXPECT_EQ(h.score({1, 0, 0.1, on_target, 1}), 0.0);
}

TEST(Critics, ClearanceRejectsCollisionAndScoresFreeSpace) {
  Grid g = grid_from_rows({"..........", "..........", ".....#....", "..........", ".........."}, 1.0);
  DistanceField f;
  f.compute(g);
  DwaConfig c;
  ClearanceCritic cc;
  CriticContext ctx = context(g, f, c);
  ctx.state = {1.5, 2.5, 0, 0.3, 0};
  cc.prepare(ctx);
  Pose2 into[2] = {{4.5, 2.5, 0}, {5.5, 2.5, 0}};
  EXPECT_LT(cc.score({0.3, 0, 0.1, into, 2}), 0.0);
  EXPECT_STREQ(cc.reject_reason(), "collision_static");
  Pose2 free_[2] = {{1.5, 1.5, 0}, {2.0, 2.5, 0}};
  const double s = cc.score({0.3, 0, 0.1, free_, 2});
  EXPECT_GE(s, 0.0);
  EXPECT_LE(s, c.clearance_cap);
  Pose2 outside[1] = {{-0.5, 2.5, 0}};
  EXPECT_LT(cc.score({0.3, 0, 0.1, outside, 1}), 0.0);
}

TEST(Critics, ClearancePredictsMovingDiscs) {
  Grid g(20, 20, 1.0);
  DistanceField f;
  f.compute(g);
  DwaConfig c;
  MovingDisc d{10.0, 5.0, -1.0, 0.0, 0.3};  // reaches x = 8 at t = 2 s
  CriticContext ctx = context(g, f, c);
  ctx.state = {8.0, 5.0, 0, 0, 0};
  ctx.discs = &d;
  ctx.disc_count = 1;
  ClearanceCritic cc;
  cc.prepare(ctx);
  EXPECT_LT(cc.clearance_at(8.0, 5.0, 2.0), 0.0);
  EXPECT_GT(cc.clearance_at(8.0, 5.0, 0.0), 1.0);
  std::vector<Pose2> stay(30, Pose2{8.0, 5.0, 0.0});
  EXPECT_LT(cc.score({0.0, 0.0, 0.1, stay.data(), 30}), 0.0);
  EXPECT_STREQ(cc.reject_reason(), "collision_moving");
}

TEST(Critics, VelocityAndPathDistance) {
  DwaConfig c;
  c.yaw_rate_share = 0.5;
  CriticContext ctx;
  ctx.config = &c;
  VelocityCritic v;
  v.prepare(ctx);
  Pose2 p[1] = {{0, 0, 0}};
  EXPECT_NEAR(v.score({c.limits.max_speed, 0, 0.1, p, 1}), 0.0, 1e-12);
  EXPECT_NEAR(v.score({c.limits.min_speed, c.limits.max_yaw_rate, 0.1, p, 1}), 1.0, 1e-12);

  Point2 path[3] = {{0, 0}, {5, 0}, {10, 0}};
  ctx.path = path;
  ctx.path_size = 3;
  ctx.state = {0, 1, 0, 0, 0};
  PathDistanceCritic pd;
  ASSERT_TRUE(pd.prepare(ctx));
  std::vector<Pose2> line(10);
  for (int i = 0; i < 10; ++i) line[i] = Pose2{0.1 * (i + 1), 1.0, 0.0};
  EXPECT_NEAR(pd.score({0.1, 0, 0.1, line.data(), 10}), 1.0, 1e-12);  // all five points 1 m off the path
  for (int i = 0; i < 10; ++i) line[i].y = 0.2 * (i + 1);             // points at i = 1,3,5,7,9 -> y = .4,.8,1.2,1.6,2
  EXPECT_NEAR(pd.score({0.1, 0, 0.1, line.data(), 10}), (0.4 + 0.8 + 1.2 + 1.6 + 2.0) / 5.0, 1e-12);
  ctx.path_size = 0;
  EXPECT_FALSE(pd.prepare(ctx));
}

TEST(DwaCritics, PathDistanceCountsOnlyThePathAhead) {
  // Robot at (5, 0) on the path (0,0)-(5,0)-(10,0). Driving back along the travelled part must cost more
  // than driving forward along the part ahead (the whole polyline scored both 0: the robot drove back).
  DwaConfig c;
  CriticContext ctx;
  ctx.config = &c;
  Point2 path[3] = {{0, 0}, {5, 0}, {10, 0}};
  ctx.path = path;
  ctx.path_size = 3;
  ctx.state = {5, 0, 0, 0, 0};
  PathDistanceCritic pd;
  ASSERT_TRUE(pd.prepare(ctx));
  std::vector<Pose2> fwd(10), back(10);
  for (int i = 0; i < 10; ++i) {
    fwd[i] = Pose2{5.0 + 0.1 * (i + 1), 0.0, 0.0};
    back[i] = Pose2{5.0 - 0.1 * (i + 1), 0.0, 3.14159};
  }
  EXPECT_NEAR(pd.score({0.1, 0, 0.1, fwd.data(), 10}), 0.0, 1e-12);
  // poses behind the robot's projection score their distance to it: 0.2, 0.4, 0.6, 0.8, 1.0
  EXPECT_NEAR(pd.score({0.1, 0, 0.1, back.data(), 10}), 0.6, 1e-12);
  // mid-segment projection: robot at (2, 0.5) -> P = (2, 0); a pose at (1, 0) is 1 m behind P
  ctx.state = {2, 0.5, 0, 0, 0};
  ASSERT_TRUE(pd.prepare(ctx));
  std::vector<Pose2> one(5, Pose2{1.0, 0.0, 0.0});
  EXPECT_NEAR(pd.score({0.1, 0, 0.1, one.data(), 5}), 1.0, 1e-12);
  EXPECT_LE(pd.score({0.1, 0, 0.1, one.data(), 5}), pd.cost_bound());
}

TEST(Dwa, StepRejectsBadInputAndReachesGoalInOpenSpace) {
  Grid g(20, 20, 0.5);
  Dwa dwa;
  DwaCommand cmd;
  EXPECT_EQ(dwa.step({std::nan(""), 0, 0, 0, 0}, {5, 5}, g, nullptr, 0, nullptr, 0, &cmd), Status::InvalidArgument);
  EXPECT_EQ(dwa.step({1, 1, 0, 0, 0}, {5, 5}, Grid(), nullptr, 0, nullptr, 0, &cmd), Status::InvalidArgument);
  MovingDisc bad{1, 1, 0, 0, -1};
  EXPECT_EQ(dwa.step({1, 1, 0, 0, 0}, {5, 5}, g, nullptr, 0, &bad, 1, &cmd), Status::InvalidArgument);
  DwaConfig badc;
  badc.dt = 0;
  Dwa bad_dwa(badc);
  EXPECT_EQ(bad_dwa.step({1, 1, 0, 0, 0}, {5, 5}, g, nullptr, 0, nullptr, 0, &cmd), Status::InvalidArgument);

  UnicycleState s{2, 2, 0, 0, 0};
  bool reached = false;
  for (int k = 0; k < 1000 && !reached; ++k) {
    ASSERT_EQ(dwa.step(s, {8, 8}, g, nullptr, 0, nullptr, 0, &cmd), Status::Success);
    reached = cmd.goal_reached;
    ASSERT_TRUE(cmd.feasible);
    Pose2 p[1];
    rollout(s, cmd.v, cmd.w, 0.1, 1, p);
    s = {p[0].x, p[0].y, p[0].theta, cmd.v, cmd.w};
  }
  EXPECT_TRUE(reached);
}

TEST(Dwa, AllCandidatesRejectedIsInfeasibleAndBrakes) {
  Grid g = grid_from_rows({"###", "#.#", "###"}, 1.0);
  Dwa dwa;
  DwaCommand cmd;
  // The robot overlaps the walls (radius 0.2 at 0.1 m from the wall): every candidate is rejected.
  ASSERT_EQ(dwa.step({1.15, 1.5, 0, 0.1, 0}, {1.5, 1.9}, g, nullptr, 0, nullptr, 0, &cmd), Status::Success);
  EXPECT_FALSE(cmd.feasible);
  EXPECT_EQ(cmd.scored, 0);
  ASSERT_EQ(cmd.n_reasons, 1);
  EXPECT_EQ(cmd.rejections[0].count, cmd.candidates);
  EXPECT_LT(cmd.v, 0.1);
}

TEST(Dwa, BrakingStaysOnTheCurrentArc) {
  // No admissible candidate (a disc sits on the robot): the DWA brakes. The last command was admissible,
  // i.e. the robot can stop on its current arc before any contact, so braking must keep the arc's
  // curvature w / v; braking w to 0 independently would straighten the path (into the obstacle the robot
  // was turning around).
  Grid g(40, 40, 0.1);
  Dwa dwa;
  DwaCommand cmd;
  const double v0 = 0.3, w0 = 0.8, R = v0 / w0;
  UnicycleState s{2.0, 1.0, 0.0, v0, w0};
  const double cx = s.x - R * std::sin(s.theta), cy = s.y + R * std::cos(s.theta);  // centre of the arc
  int steps = 0;
  while (s.v > 1e-12 && steps < 100) {
    const MovingDisc on_robot{s.x, s.y, 0.0, 0.0, 0.1};
    ASSERT_EQ(dwa.step(s, {3.9, 3.9}, g, nullptr, 0, &on_robot, 1, &cmd), Status::Success);
    ASSERT_FALSE(cmd.feasible);
    EXPECT_NEAR(cmd.v, std::max(0.0, s.v - dwa.config().limits.max_accel * dwa.config().dt), 1e-12);
    EXPECT_NEAR(cmd.w * v0, cmd.v * w0, 1e-12);  // same curvature
    Pose2 p[1];
    rollout(s, cmd.v, cmd.w, dwa.config().dt, 1, p);
    s = {p[0].x, p[0].y, p[0].theta, cmd.v, cmd.w};
    EXPECT_NEAR(std::hypot(s.x - cx, s.y - cy), R, 1e-9) << "left the arc at step " << steps;
    ++steps;
  }
  EXPECT_EQ(steps, 15);  // 0.3 m/s at 0.2 m/s^2, 0.1 s steps
  EXPECT_EQ(s.v, 0.0);
  EXPECT_EQ(s.w, 0.0);
}

TEST(Dwa, SubgoalIsFarthestVisiblePathPoint) {
  // Wall between the robot and the far part of an L-shaped path.
  Grid g = grid_from_rows({"..........", "..........", "......#...", "......#...", "......#...", ".........."}, 1.0);
  DistanceField f;
  f.compute(g);
  Point2 path[3] = {{0.5, 0.5}, {8.5, 0.5}, {8.5, 5.5}};
  int seg = -1;
  Point2 h = select_subgoal(path, 3, {0.5, 0.5}, g, f, 0.2, 100.0, false, &seg);
  EXPECT_NEAR(h.x, 8.5, 1e-9);  // the corner is visible along the bottom row
  EXPECT_EQ(seg, 1);            // and the vertical leg is partly visible too
  h = select_subgoal(path, 3, {0.5, 0.5}, g, f, 0.2, 3.0, false, &seg);
  EXPECT_LE(std::hypot(h.x - 0.5, h.y - 0.5), 3.0 + 1e-9);
  EXPECT_NEAR(h.y, 0.5, 1e-9);
}
