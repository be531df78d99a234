#include "planning/path_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

namespace seekbench::planning {
namespace {

std::optional<Eigen::Vector2i> Snap(const OccupancyGrid& g, const Eigen::Vector2i& c,
                                    double radius_m) {
  if (g.Free(c)) return c;
  const int r = static_cast<int>(std::ceil(radius_m / g.resolution()));
  std::optional<Eigen::Vector2i> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const Eigen::Vector2i n = c + Eigen::Vector2i(dx, dy);
      const int d2 = dx * dx + dy * dy;
      if (d2 <= r * r && d2 < best_d2 && g.Free(n)) best = n, best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

const char* PlanStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kStartBlocked:
      return "start_blocked";
    case PlanStatus::kGoalBlocked:
      return "goal_blocked";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  return "?";
}

PlanResult PlanPath(const OccupancyGrid& grid, const Eigen::Vector2d& start_W,
                    const Eigen::Vector2d& goal_W, const PathPlanParams& params) {
  PlanResult out;
  const auto s = Snap(grid, grid.ToCell(start_W), params.snap_radius_m);
  if (!s) return out.status = PlanStatus::kStartBlocked, out;
  const auto g = Snap(grid, grid.ToCell(goal_W), params.snap_radius_m);
  if (!g) return out.status = PlanStatus::kGoalBlocked, out;
  const int w = grid.width(), h = grid.height();
  const double res = grid.resolution();
  auto idx = [w](const Eigen::Vector2i& c) { return c.y() * w + c.x(); };
  std::vector<double> cost(static_cast<std::size_t>(w) * h,
                           std::numeric_limits<double>::infinity());
  std::vector<int> parent(cost.size(), -1);
  auto heuristic = [&](const Eigen::Vector2i& c) {
    const double dx = std::abs(c.x() - g->x()), dy = std::abs(c.y() - g->y());
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[idx(*s)] = 0;
  open.push({heuristic(*s), idx(*s)});
  const int goal = idx(*g);
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    const Eigen::Vector2i c(i % w, i / w);
    if (f - heuristic(c) > cost[i] + 1e-9) continue;
    ++out.expanded;
    if (i == goal) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const Eigen::Vector2i n = c + Eigen::Vector2i(dx, dy);
        if (!grid.Free(n)) continue;
        const double step = res * ((dx && dy) ? std::sqrt(2.0) : 1.0);
        const double shortfall = std::max(0.0, params.clearance_preferred_m - grid.Clearance(n)) /
                                 params.clearance_preferred_m;
        const double tight = grid.Comfortable(n) ? 0.0 : params.tight_weight;
        const double nc = cost[i] + step * (1.0 + params.clearance_weight * shortfall + tight);
        const int j = idx(n);
        if (nc < cost[j]) {
          cost[j] = nc;
          parent[j] = i;
          open.push({nc + heuristic(n), j});
        }
      }
    }
  }
  if (!std::isfinite(cost[goal])) return out.status = PlanStatus::kNoPath, out;
  std::vector<Eigen::Vector2d> cells;
  for (int i = goal; i != -1; i = parent[i]) cells.push_back(grid.ToWorld({i % w, i / w}));
  std::reverse(cells.begin(), cells.end());
  cells.front() = grid.Free(grid.ToCell(start_W)) ? start_W : cells.front();
  cells.back() = grid.Free(grid.ToCell(goal_W)) ? goal_W : cells.back();
  // Shortcut: from each kept point, jump to the farthest visible cell on the path.
  out.waypoints.push_back(cells.front());
  std::size_t k = 0;
  while (k + 1 < cells.size()) {
    std::size_t far = k + 1;
    for (std::size_t j = cells.size() - 1; j > k + 1; --j) {
      if (grid.SegmentFree(cells[k], cells[j], /*comfortable=*/true)) {
        far = j;
        break;
      }
    }
    out.waypoints.push_back(cells[far]);
    k = far;
  }
  if (!grid.Free(grid.ToCell(start_W))) out.waypoints.insert(out.waypoints.begin(), start_W);
  if (!grid.Free(grid.ToCell(goal_W))) out.waypoints.push_back(goal_W);
  for (std::size_t i = 1; i < out.waypoints.size(); ++i) {
    out.length_m += (out.waypoints[i] - out.waypoints[i - 1]).norm();
  }
  out.status = PlanStatus::kOk;
  return out;
}

}  // namespace seekbench::planning
