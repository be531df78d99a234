#include "planning/arm_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace seekbench::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Allocator Make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::vector<std::pair<std::string, Allocator>>& Planners() {
  static const std::vector<std::pair<std::string, Allocator>> planners = {
      {"RRTConnect", Make<og::RRTConnect>()},
      {"RRT", Make<og::RRT>()},
      {"RRTstar", Make<og::RRTstar>()},
      {"BiTRRT", Make<og::BiTRRT>()},
      {"LazyRRT", Make<og::LazyRRT>()},
      {"PRM", Make<og::PRM>()},
      {"PRMstar", Make<og::PRMstar>()},
      {"LazyPRM", Make<og::LazyPRM>()},
      {"KPIECE1", Make<og::KPIECE1>()},
      {"BKPIECE1", Make<og::BKPIECE1>()},
      {"LBKPIECE1", Make<og::LBKPIECE1>()},
      {"EST", Make<og::EST>()},
      {"BiEST", Make<og::BiEST>()},
      {"SBL", Make<og::SBL>()},
      {"STRIDE", Make<og::STRIDE>()},
      {"PDST", Make<og::PDST>()},
      {"FMT", Make<og::FMT>()},
      {"BITstar", Make<og::BITstar>()}};
  return planners;
}

double Distance(const robots::ArmQ& a, const robots::ArmQ& b) {
  double s = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) s += (b[i] - a[i]) * (b[i] - a[i]);
  return std::sqrt(s);
}

}  // namespace

const std::vector<std::string>& ArmPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, make] : Planners()) n.push_back(name);
    return n;
  }();
  return names;
}

const char* ArmPlanStatusName(ArmPlanStatus s) {
  switch (s) {
    case ArmPlanStatus::kOk:
      return "ok";
    case ArmPlanStatus::kStartInCollision:
      return "start_in_collision";
    case ArmPlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case ArmPlanStatus::kNoPath:
      return "no_path";
  }
  return "?";
}

double ArmPath::duration_s() const {
  double t = 0;
  for (double d : durations_s) t += d;
  return t;
}

std::vector<double> TimeArmPath(const std::vector<robots::ArmQ>& waypoints,
                                const robots::ShellyParams& robot, const ArmPlanParams& params) {
  std::vector<double> durations;
  const robots::ArmQ max_v = robots::ArmMaxVelocity(robot), max_a = robots::ArmMaxAccel(robot);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    double t = 0;
    for (Eigen::Index i = 0; i < waypoints[k].size(); ++i) {
      const double d = std::abs(waypoints[k][i] - waypoints[k - 1][i]);
      const double v = params.speed_scale * max_v[i];
      const double a = params.speed_scale * max_a[i];
      // Rest to rest: a triangle if the joint never reaches v, else a trapezoid.
      const double tri = 2.0 * std::sqrt(d / a);
      t = std::max(t, d <= v * v / a ? tri : d / v + v / a);
    }
    durations.push_back(t);
  }
  return durations;
}

ArmPath PlanArmPath(const ArmCollisionChecker& checker, const robots::ArmQ& from,
                    const robots::ArmQ& to, const ArmPlanParams& params) {
  const auto start_time = std::chrono::steady_clock::now();
  const long long checks0 = checker.checks();
  const auto found = std::find_if(Planners().begin(), Planners().end(),
                                  [&](const auto& p) { return p.first == params.planner; });
  if (found == Planners().end()) {
    throw std::invalid_argument("unknown arm planner '" + params.planner + "'");
  }
  ArmPath path;
  auto finish = [&](ArmPlanStatus status) {
    path.status = status;
    path.checks = checker.checks() - checks0;
    if (status == ArmPlanStatus::kOk) {
      path.durations_s = TimeArmPath(path.waypoints, checker.robot(), params);
      for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
        path.length_rad += Distance(path.waypoints[k - 1], path.waypoints[k]);
      }
    }
    path.plan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time)
            .count();
    return path;
  };
  path.contact = checker.Contact(from);
  if (!path.contact.empty()) return finish(ArmPlanStatus::kStartInCollision);
  path.contact = checker.Contact(to);
  if (!path.contact.empty()) return finish(ArmPlanStatus::kGoalInCollision);
  if (params.direct_first && checker.SegmentFree(from, to, params.resolution_rad)) {
    path.waypoints = {from, to};
    path.direct = true;
    return finish(ArmPlanStatus::kOk);
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(params.seed);
  const robots::ShellyParams& robot = checker.robot();
  const int dof = robots::ArmDof(robot);
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  const robots::ArmQ lo = robots::ArmMin(robot), hi = robots::ArmMax(robot);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, std::min(lo[i], std::min(from[i], to[i])));
    bounds.setHigh(i, std::max(hi[i], std::max(from[i], to[i])));
  }
  space->setBounds(bounds);
  auto as_q = [dof](const ob::State* s) {
    return robots::ArmQ(
        Eigen::Map<const robots::ArmQ>(s->as<ob::RealVectorStateSpace::StateType>()->values, dof));
  };
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker(
      [&checker, as_q](const ob::State* s) { return checker.Free(as_q(s)); });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(params.resolution_rad /
                                                                  space->getMaximumExtent());
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int i = 0; i < dof; ++i) {
    start[i] = from[i];
    goal[i] = to[i];
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(found->second(setup.getSpaceInformation()));
  // Stop after a number of checks from now: the same work whatever the load.
  auto after_checks = [&checker](long long budget) {
    const long long stop = checker.checks() + budget;
    return ob::PlannerTerminationCondition([&checker, stop] { return checker.checks() >= stop; });
  };
  if (setup.solve(after_checks(params.max_checks)) != ob::PlannerStatus::EXACT_SOLUTION) {
    return finish(ArmPlanStatus::kNoPath);
  }
  if (params.simplify_checks > 0) setup.simplifySolution(after_checks(params.simplify_checks));
  const og::PathGeometric& solution = setup.getSolutionPath();
  for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
    path.waypoints.push_back(as_q(solution.getState(i)));
  }
  return finish(ArmPlanStatus::kOk);
}

}  // namespace seekbench::planning
