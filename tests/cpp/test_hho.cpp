#include <gtest/gtest.h>

#include <cmath>

#include "gridnav/hho.hpp"
#include "test_util.hpp"

using namespace gridnav;
using gridnav_test::grid_from_rows;

namespace {
HhoParams small(std::uint64_t seed = 0) {
  HhoParams p;
  p.hawks = 30;
  p.iterations = 100;
  p.waypoints = 4;
  p.seed = seed;
  return p;
}
bool all_segments_free(const Grid& g, const std::vector<Point2>& w) {
  for (std::size_t i = 1; i < w.size(); ++i)
    if (segment_blocked_cells(g, w[i - 1], w[i]) != 0) return false;
  return true;
}
Grid walls_map() {
  return grid_from_rows({
      "....................",
      "....................",
      "......#.............",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      "......#......#......",
      ".............#......",
      "....................",
      "....................",
  });
}
}  // namespace

TEST(HhoRng, DeterministicAndUniform) {
  Xoshiro256 a(42), b(42), c(43);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Xoshiro256 r(1);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double z = r.normal();
    sum += z;
    sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(sq / n, 1.0, 0.05);
}

TEST(HhoFormulas, LevySigmaAndStep) {
  // sigma(1.5) = (Gamma(2.5) sin(0.75 pi) / (Gamma(1.25) 1.5 2^0.25))^(1/1.5) = 0.6966...
  const double num = std::tgamma(2.5) * std::sin(0.75 * M_PI);
  const double den = std::tgamma(1.25) * 1.5 * std::pow(2.0, 0.25);
  const double sigma = std::pow(num / den, 1.0 / 1.5);
  EXPECT_NEAR(levy_sigma(1.5), sigma, 1e-12);
  EXPECT_NEAR(levy_sigma(1.5), 0.69657, 1e-5);
  EXPECT_NEAR(levy_step(0.3, -0.5, 1.5), 0.01 * 0.3 * sigma / std::pow(0.5, 1.0 / 1.5), 1e-15);
  EXPECT_NEAR(levy_step(-1.2, 2.0, 1.5, 1.0), -1.2 * sigma / std::pow(2.0, 1.0 / 1.5), 1e-12);
  EXPECT_EQ(levy_step(1.0, 0.0, 1.5), 0.0);
  // On fixed seeded draws.
  Xoshiro256 r(7);
  const double u = r.normal(), v = r.normal();
  EXPECT_NEAR(levy_step(u, v, 1.5), 0.01 * u * sigma / std::pow(std::fabs(v), 2.0 / 3.0), 1e-15);
}

TEST(HhoFormulas, EnergyAndJump) {
  EXPECT_DOUBLE_EQ(escaping_energy(0.5, 0, 200), 1.0);
  EXPECT_DOUBLE_EQ(escaping_energy(0.5, 100, 200), 0.5);
  EXPECT_DOUBLE_EQ(escaping_energy(-1.0, 150, 200), -0.5);
  EXPECT_DOUBLE_EQ(escaping_energy(0.9, 200, 200), 0.0);
  EXPECT_DOUBLE_EQ(escaping_energy(0.5, 0, 200, 3.0), 1.5);
  Xoshiro256 r(3);
  for (int t = 0; t < 200; t += 17) {
    const double e0 = 2.0 * r.uniform() - 1.0;
    const double e = escaping_energy(e0, t, 200);
    EXPECT_NEAR(e, 2.0 * e0 * (1.0 - t / 200.0), 1e-15);
    EXPECT_LE(std::fabs(e), 2.0 * (1.0 - t / 200.0));
  }
  EXPECT_DOUBLE_EQ(jump_strength(0.25), 1.5);
  EXPECT_DOUBLE_EQ(jump_strength(0.0), 2.0);
}

TEST(HhoSegment, Traversal) {
  Grid g = grid_from_rows({
      ".....",
      "..#..",
      ".....",
  });
  EXPECT_EQ(segment_blocked_cells(g, {0, 0}, {4, 0}), 0);
  EXPECT_EQ(segment_blocked_cells(g, {0, 1}, {4, 1}), 1);
  EXPECT_EQ(segment_blocked_cells(g, {2, 0}, {2, 2}), 1);
  EXPECT_EQ(segment_blocked_cells(g, {0, 0}, {4, 2}), 1);   // through the blocked centre
  EXPECT_EQ(segment_blocked_cells(g, {1, 0}, {3, 2}), 1);   // diagonal through (2, 1)
  // Diagonal from (1, 0) to (2, 1)... passes the corner between (1,1)-(2,0): (2,1) is the end cell.
  EXPECT_EQ(segment_blocked_cells(g, {1, 2}, {3, 0}), 1);
  // Corner touch: (1.5, 0.5) is the corner of cells (1,0),(2,0),(1,1),(2,1): counts (2,1).
  EXPECT_EQ(segment_blocked_cells(g, {1, 0}, {2, 1}), 1);
  EXPECT_EQ(segment_blocked_cells(g, {0.2, 0.1}, {0.3, 0.2}), 0);
  EXPECT_EQ(segment_blocked_cells(g, {3.4, 0.0}, {3.4, 2.0}), 0);
  EXPECT_EQ(segment_blocked_cells(g, {2.49, 0.0}, {2.49, 2.0}), 1);  // grazes the blocked cell's edge region
  EXPECT_EQ(segment_blocked_cells(g, {2.51, 0.0}, {2.51, 2.0}), 0);
}

TEST(HhoPlanner, OpenMapStraightish) {
  Grid g(20, 20);
  HhoPlanner p(small());
  PlanResult r = p.plan(g, {1, 1}, {18, 18});
  ASSERT_TRUE(r.found()) << r.message;
  ASSERT_EQ(r.waypoints.size(), 6u);
  EXPECT_DOUBLE_EQ(r.waypoints.front().x, 1.0);
  EXPECT_DOUBLE_EQ(r.waypoints.back().y, 18.0);
  EXPECT_TRUE(all_segments_free(g, r.waypoints));
  const double straight = std::hypot(17.0, 17.0);
  EXPECT_GE(r.metrics.length, straight - 1e-9);
  EXPECT_LT(r.metrics.length, straight * 1.05);
  EXPECT_DOUBLE_EQ(r.cost, r.metrics.length);
  EXPECT_EQ(r.metrics.nodes, 6u);
  EXPECT_GT(r.expansions, 30u * 100u);  // every hawk each iteration, plus the dives
}

TEST(HhoPlanner, WallsCollisionFreeAndImproves) {
  Grid g = walls_map();
  HhoParams prm = small(5);
  prm.hawks = 50;
  prm.iterations = 200;
  HhoPlanner p(prm);
  PlanResult r = p.plan(g, {1, 1}, {18, 18});
  ASSERT_TRUE(r.found()) << r.message;
  EXPECT_TRUE(all_segments_free(g, r.waypoints));
  const auto& h = p.history();
  ASSERT_EQ(h.size(), 200u);
  for (std::size_t i = 1; i < h.size(); ++i) EXPECT_LE(h[i], h[i - 1]);
  EXPECT_LT(h.back(), h.front());
  EXPECT_NEAR(h.back(), r.metrics.length, 1e-9);
  EXPECT_NEAR(p.fitness_of(g, r.waypoints), r.metrics.length, 1e-9);
}

TEST(HhoPlanner, SeedReproducible) {
  Grid g = walls_map();
  HhoPlanner a(small(11)), b(small(11)), c(small(12));
  PlanResult ra = a.plan(g, {1, 1}, {18, 18}), rb = b.plan(g, {1, 1}, {18, 18}), rc = c.plan(g, {1, 1}, {18, 18});
  ASSERT_EQ(ra.waypoints.size(), rb.waypoints.size());
  for (std::size_t i = 0; i < ra.waypoints.size(); ++i) {
    EXPECT_EQ(ra.waypoints[i].x, rb.waypoints[i].x);
    EXPECT_EQ(ra.waypoints[i].y, rb.waypoints[i].y);
  }
  EXPECT_EQ(ra.expansions, rb.expansions);
  EXPECT_EQ(a.history(), b.history());
  EXPECT_NE(a.history(), c.history());
  // The same planner object run twice gives the same answer (reseeded per query).
  PlanResult ra2 = a.plan(g, {1, 1}, {18, 18});
  EXPECT_EQ(ra2.expansions, ra.expansions);
}

TEST(HhoPlanner, BadQueriesAndParams) {
  Grid g = walls_map();
  HhoPlanner p(small());
  EXPECT_EQ(p.plan(g, {-1, 0}, {5, 5}).status, Status::InvalidStart);
  EXPECT_EQ(p.plan(g, {6, 5}, {5, 5}).status, Status::InvalidStart);
  EXPECT_EQ(p.plan(g, {0, 0}, {20, 5}).status, Status::InvalidGoal);
  PlanResult same = p.plan(g, {3, 3}, {3, 3});
  EXPECT_TRUE(same.found());
  EXPECT_EQ(same.waypoints.size(), 1u);
  HhoParams bad = small();
  bad.hawks = 1;
  EXPECT_EQ(bad.validate(), Status::InvalidArgument);
  EXPECT_EQ(p.set_params(bad), Status::InvalidArgument);
  EXPECT_EQ(p.params().hawks, 30);
  HhoPlanner q(bad);
  EXPECT_EQ(q.plan(g, {0, 0}, {1, 1}).status, Status::InvalidArgument);
  for (auto f : {+[](HhoParams& x) { x.iterations = 0; }, +[](HhoParams& x) { x.waypoints = 0; },
                 +[](HhoParams& x) { x.segment_penalty = NAN; }, +[](HhoParams& x) { x.levy_beta = 0.0; },
                 +[](HhoParams& x) { x.levy_beta = 2.5; }, +[](HhoParams& x) { x.cell_penalty = -1.0; }}) {
    HhoParams b2 = small();
    f(b2);
    EXPECT_EQ(b2.validate(), Status::InvalidArgument);
  }
}

TEST(HhoPlanner, BlockedGoalRegionGivesNoPath) {
  // The goal is walled in: no collision-free polyline exists, so the result is NoPath, never a fake path.
  Grid g = grid_from_rows({
      "..........",
      "..........",
      "......###.",
      "......#.#.",
      "......###.",
  });
  HhoPlanner p(small());
  PlanResult r = p.plan(g, {0, 0}, {7, 3});
  EXPECT_EQ(r.status, Status::NoPath);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(p.history().size(), 100u);
  // The best polyline is still available (start, K waypoints, goal) and it does collide.
  ASSERT_EQ(p.best_polyline().size(), 6u);
  EXPECT_FALSE(all_segments_free(g, p.best_polyline()));
  EXPECT_GT(p.fitness_of(g, p.best_polyline()), 100.0);
}
