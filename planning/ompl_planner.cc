#include "planning/ompl_planner.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

namespace seekbench::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

PlanResult PlanPathOmpl(const OccupancyGrid& grid, const Eigen::Vector2d& start_W,
                        const Eigen::Vector2d& goal_W, const OmplPlanParams& params) {
  PlanResult r;
  if (!grid.Free(grid.ToCell(start_W))) {
    r.status = PlanStatus::kStartBlocked;
    return r;
  }
  if (!grid.Free(grid.ToCell(goal_W))) {
    r.status = PlanStatus::kGoalBlocked;
    return r;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(params.seed);
  auto space = std::make_shared<ob::SE2StateSpace>();
  const Eigen::Vector2d lo = grid.ToWorld({0, 0}),
                        hi = grid.ToWorld({grid.width() - 1, grid.height() - 1});
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x());
  bounds.setLow(1, lo.y());
  bounds.setHigh(0, hi.x());
  bounds.setHigh(1, hi.y());
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&grid](const ob::State* s) {
    const auto* x = s->as<ob::SE2StateSpace::StateType>();
    return grid.Free(grid.ToCell(Eigen::Vector2d(x->getX(), x->getY())));
  });
  // Check motions every half cell.
  setup.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * grid.resolution() /
                                                                  space->getMaximumExtent());
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(start_W.x(), start_W.y());
  start->setYaw(0.0);
  goal->setXY(goal_W.x(), goal_W.y());
  goal->setYaw(0.0);
  setup.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
  setup.setPlanner(planner);
  if (setup.solve(params.time_limit_s) != ob::PlannerStatus::EXACT_SOLUTION) {
    r.status = PlanStatus::kNoPath;
    return r;
  }
  setup.simplifySolution(params.simplify_s);
  ob::PlannerData data(setup.getSpaceInformation());
  setup.getPlannerData(data);
  r.expanded = static_cast<int>(data.numVertices());
  const og::PathGeometric& path = setup.getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* x = path.getState(i)->as<ob::SE2StateSpace::StateType>();
    r.waypoints.emplace_back(x->getX(), x->getY());
    if (i > 0) r.length_m += (r.waypoints[i] - r.waypoints[i - 1]).norm();
  }
  r.status = PlanStatus::kOk;
  return r;
}

}  // namespace seekbench::planning
