// Inflation costs as nav2's inflation layer, from the exact distance field (include/gridnav/costmap.hpp).
#include "gridnav/costmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gridnav {

Validation InflationParams::validate() const {
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!nonneg(robot_radius_m)) return Validation::fail("robot_radius_m", "must be finite and >= 0");
  if (!nonneg(inflation_radius_m)) return Validation::fail("inflation_radius_m", "must be finite and >= 0");
  if (!nonneg(cost_scaling_factor)) return Validation::fail("cost_scaling_factor", "must be finite and >= 0");
  return Validation{};
}

std::uint8_t inflation_cost(double distance_cells, double resolution_m, const InflationParams& p) {
  // nav2_costmap_2d InflationLayer::computeCost, term by term.
  if (distance_cells == 0.0) return kCostLethal;
  const double d_m = distance_cells * resolution_m;
  if (d_m <= p.robot_radius_m) return kCostInscribed;
  const double factor = std::exp(-1.0 * p.cost_scaling_factor * (d_m - p.robot_radius_m));
  return static_cast<std::uint8_t>(static_cast<double>(kCostMaxNonLethal) * factor);
}

Status Costmap::compute(const Grid& grid, const InflationParams& params) {
  if (grid.empty() || !params.validate().ok()) {
    grid_ = Grid();
    cost_.clear();
    return Status::InvalidArgument;
  }
  params_ = params;
  source_revision_ = grid.revision();
  // 1. Exact centre-to-centre distances to the nearest obstacle cell (unknown counts unless unknown_is_free).
  field_.compute(grid, params.unknown_is_free);
  const std::size_t n = grid.size();
  cost_.resize(n);
  if (grid_.width() != grid.width() || grid_.height() != grid.height() || grid_.resolution() != grid.resolution() ||
      grid_.origin().x != grid.origin().x || grid_.origin().y != grid.origin().y ||
      grid_.origin_yaw() != grid.origin_yaw())
    grid_ = Grid(grid.width(), grid.height(), grid.resolution(), grid.origin(), grid.origin_yaw());
  const double res = grid.resolution();
  // nav2 inflates cells whose distance (cells) is <= cellDistance(inflation_radius) = ceil(radius / resolution).
  // The quotient is rounded to 1e-9 first so that 0.3 / 0.05 = 5.999999... counts as 6 cells, not 7.
  const double q = params.inflation_radius_m / res;
  const double cell_radius = std::ceil(q - 1e-9 * std::max(1.0, q));
  const std::uint8_t* src = grid.data();
  const double* dist = field_.data();
  std::uint8_t* view = grid_.mutable_data();
  // 2. Per cell: the nav2 cost of its distance; unknown cells keep NO_INFORMATION.
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t c;
    if (src[i] == kUnknown) {
      c = kCostUnknown;
    } else if (src[i] != kFree) {
      c = kCostLethal;
    } else {
      // The field stores sqrt(k) * resolution for an integer k (squared cells); recover k exactly so that d is
      // the same sqrt(k) nav2's transform gives (no rounding at the inscribed and cut-off boundaries).
      const double q2 = dist[i] / res;  // +inf when the grid has no obstacle: cost 0
      const double d_cells = std::isfinite(q2) ? std::sqrt(std::round(q2 * q2)) : q2;
      c = d_cells > cell_radius ? kCostFree : inflation_cost(d_cells, res, params);
    }
    cost_[i] = c;
    view[i] = c == kCostUnknown ? kUnknown : (c >= kCostInscribed ? kOccupied : kFree);
  }
  grid_.touch();
  return Status::Success;
}

Status snap_goal(const Grid& grid, Cell2 start, Cell2 goal, double tolerance_cells, Cell2& out, bool unknown_is_free,
                 bool corner_cutting) {
  if (!std::isfinite(tolerance_cells) || tolerance_cells < 0.0) return Status::InvalidArgument;
  if (!grid.is_free(start.x, start.y, unknown_is_free)) return Status::InvalidStart;
  // 1. The start's connected component (flood fill over free cells).
  const int w = grid.width(), h = grid.height();
  std::vector<std::uint8_t> seen(grid.size(), 0);
  std::vector<std::int32_t> stack;
  stack.push_back(static_cast<std::int32_t>(grid.index(start.x, start.y)));
  seen[grid.index(start.x, start.y)] = 1;
  const int nb = corner_cutting ? 8 : 4;
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!stack.empty()) {
    const std::int32_t i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    for (int k = 0; k < nb; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!grid.is_free(nx, ny, unknown_is_free)) continue;
      const std::size_t j = grid.index(nx, ny);
      if (seen[j]) continue;
      seen[j] = 1;
      stack.push_back(static_cast<std::int32_t>(j));
    }
  }
  // 2. The nearest reached cell within the tolerance disc around the goal (which may lie outside the grid).
  const double r = tolerance_cells;
  const double r2 = r * r * (1.0 + 1e-12);
  const auto clampi = [](double v, int lo, int hi) {
    return static_cast<int>(std::max<double>(lo, std::min<double>(hi, v)));
  };
  const int x0 = clampi(std::floor(goal.x - r), 0, w - 1), x1 = clampi(std::ceil(goal.x + r), 0, w - 1);
  const int y0 = clampi(std::floor(goal.y - r), 0, h - 1), y1 = clampi(std::ceil(goal.y + r), 0, h - 1);
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double dx = double(x) - goal.x, dy = double(y) - goal.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 > r2 || d2 >= best || !seen[grid.index(x, y)]) continue;
      best = d2;
      out = Cell2{x, y};
      found = true;
    }
  }
  return found ? Status::Success : Status::NoPath;
}

}  // namespace gridnav
