#include "planning/frontier.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace seekbench::planning {
namespace {

const Eigen::Vector2i kFour[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

}  // namespace

bool IsFrontierCell(const OccupancyGrid& g, const Eigen::Vector2i& c) {
  if (!g.Known(c) || g.Occupied(c) || g.SeenObstacle(c)) return false;
  for (const auto& d : kFour) {
    const Eigen::Vector2i n = c + d;
    if (g.InBounds(n) && !g.Known(n)) return true;
  }
  return false;
}

bool NearFrontier(const OccupancyGrid& g, const Eigen::Vector2d& p_W, double radius_m) {
  const Eigen::Vector2i c = g.ToCell(p_W);
  const int r = static_cast<int>(std::ceil(radius_m / g.resolution()));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (IsFrontierCell(g, c + Eigen::Vector2i(dx, dy))) return true;
  return false;
}

std::vector<Frontier> FindFrontiers(const OccupancyGrid& g, const Eigen::Vector2d& from_W,
                                    const std::vector<Eigen::Vector2d>& blacklist,
                                    const FrontierParams& p) {
  std::vector<Frontier> out;
  const Eigen::Vector2i start = g.ToCell(from_W);
  if (!g.InBounds(start)) return out;
  const int w = g.width(), n = w * g.height();
  const auto index = [w](const Eigen::Vector2i& c) { return c.y() * w + c.x(); };
  // Path lengths (8-connected Dijkstra) over the cells the robot's centre may take.
  std::vector<float> dist(n, -1.0f);
  std::vector<std::uint8_t> done(n, 0);
  std::priority_queue<std::pair<float, int>, std::vector<std::pair<float, int>>, std::greater<>> q;
  dist[index(start)] = 0.0f;
  q.push({0.0f, index(start)});
  const float r = static_cast<float>(g.resolution());
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (done[i]) continue;
    done[i] = 1;
    const Eigen::Vector2i c(i % w, i / w);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const Eigen::Vector2i m = c + Eigen::Vector2i(dx, dy);
        if (!g.Free(m)) continue;
        const int j = index(m);
        const float nd = d + r * ((dx && dy) ? 1.41421356f : 1.0f);
        if (!done[j] && (dist[j] < 0 || nd < dist[j])) {
          dist[j] = nd;
          q.push({nd, j});
        }
      }
    }
  }
  // Frontiers: 8-connected groups of frontier cells (free of obstacles, not of the robot's
  // inflation: a doorway's frontier spans the opening). Each is driven to from the reachable
  // cell within reach_m of it nearest its centroid, keeping the full margin if one can.
  const int reach = static_cast<int>(std::ceil(p.reach_m / g.resolution()));
  std::vector<std::uint8_t> clustered(n, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2i c0(i % w, i / w);
    if (clustered[i] || !IsFrontierCell(g, c0)) continue;
    std::vector<Eigen::Vector2i> cells;
    Eigen::Vector2d toward(0, 0), sum(0, 0);
    std::vector<int> stack{i};
    clustered[i] = 1;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const Eigen::Vector2i kc(k % w, k / w);
      cells.push_back(kc);
      sum += kc.cast<double>();
      for (const auto& o : kFour) {
        if (g.InBounds(kc + o) && !g.Known(kc + o)) toward += o.cast<double>();
      }
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector2i m = kc + Eigen::Vector2i(dx, dy);
          if (!g.InBounds(m) || clustered[index(m)] || !IsFrontierCell(g, m)) continue;
          clustered[index(m)] = 1;
          stack.push_back(index(m));
        }
      }
    }
    if (static_cast<int>(cells.size()) < p.min_cells) continue;
    const Eigen::Vector2d centroid = sum / static_cast<double>(cells.size());
    int goal = -1;
    double goal_off = 1e18;
    for (const auto& k : cells) {
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const Eigen::Vector2i m = k + Eigen::Vector2i(dx, dy);
          if (!g.InBounds(m) || dist[index(m)] < 0 || dx * dx + dy * dy > reach * reach) continue;
          // With the full margin where there is one: the grid's cells are coarser than the
          // hard margin, and a goal on its edge puts the base against the wall.
          const double off =
              (m.cast<double>() - centroid).squaredNorm() + (g.Comfortable(m) ? 0.0 : 1e6);
          if (off < goal_off) goal_off = off, goal = index(m);
        }
      }
    }
    if (goal < 0) continue;  // not reachable through known free space
    Frontier f;
    f.goal_W = g.ToWorld({goal % w, goal / w});
    f.distance_m = dist[goal];
    f.cells = static_cast<int>(cells.size());
    if (toward.norm() > 1e-9) f.unknown_dir = toward.normalized();
    bool banned = false;
    for (const auto& b : blacklist) banned = banned || (b - f.goal_W).norm() < p.blacklist_radius_m;
    if (!banned) out.push_back(f);
  }
  std::sort(out.begin(), out.end(),
            [](const Frontier& a, const Frontier& b) { return a.distance_m < b.distance_m; });
  return out;
}

}  // namespace seekbench::planning
