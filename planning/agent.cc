#include "planning/agent.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "planning/request.h"

namespace seekbench::planning {

Agent::Agent(PriorMap map, robots::ShellyParams robot, perception::Recognizer recognizer,
             std::unique_ptr<SearchPolicy> policy, AgentParams params, Rng rng)
    : robot_(robot),
      recognizer_(std::move(recognizer)),
      policy_(std::move(policy)),
      p_(params),
      rng_(rng),
      k_(std::move(map), robot_, p_),
      follower_(p_.follower),
      ctx_{p_, robot_, recognizer_, k_, events_, follower_, robots::BaseLaserInBase(robot_)},
      executive_(&ctx_, policy_.get(), &rng_) {}

void Agent::GrantPrivileges(Privileged* privileged, PrivilegeSet which) {
  if (!which.on.empty() && !privileged) {
    throw std::invalid_argument("privileges " + which.Text() + " without ground truth to grant");
  }
  ctx_.privileged = privileged;
  ctx_.privileges = std::move(which);
}

void Agent::SetSearchPolicy(std::unique_ptr<SearchPolicy> policy) {
  if (state() == QueryState::kSearching) {
    throw std::logic_error("Agent::SetSearchPolicy during a query");
  }
  policy_ = std::move(policy);
  executive_.SetPolicy(policy_.get());
}

void Agent::SetWordVectors(std::shared_ptr<const perception::WordVectors> words) {
  words_ = std::move(words);
  perception::SemanticMemory memory(words_.get(), k_.memory.containers(),
                                    p_.semantic_buffer_images);
  for (int i = 0; i < k_.memory.containers(); ++i) {
    for (const auto& image : k_.memory.Images(i)) memory.Add(i, image);
  }
  k_.memory = std::move(memory);
  executive_.SetWordVectors(words_.get());
}

void Agent::StartPassiveLearning(double seconds, double stamp_s) {
  executive_.StartPassiveLearning(stamp_s + seconds, rng_.Child("wander"));
  last_stamp_s_ = stamp_s;
  std::ostringstream detail;
  detail << "wandering " << seconds << " s; buffer " << p_.semantic_buffer_images << " pictures";
  ctx_.Log(stamp_s, EventType::kPassiveLearning, -1, detail.str());
}

void Agent::StartQuery(const std::string& request, double stamp_s,
                       const std::optional<Caller>& caller) {
  request_ss_ = ResolveRequest(ctx_, words_.get(), request, stamp_s);
  executive_.StartQuery();
  k_.caller = caller;
  place_person_ = true;
  last_stamp_s_ = stamp_s;
}

Command Agent::Step(const Observation& obs) {
  const double t = obs.stamp_s;
  const double dt = std::max(1e-3, t - last_stamp_s_);
  last_stamp_s_ = t;
  executive_.EndLearningIfDue(t);
  const bool learning = state() == QueryState::kLearning;
  if (state() != QueryState::kSearching && !learning) return ctx_.Hold();
  // The updaters: what the robot knows after this observation.
  const Pose2 pose = ctx_.privileges.Has(Privilege::kLocalization)
                         ? (k_.estimate = ctx_.privileged->TruePose())
                         : localizer_.Update(ctx_, obs);
  UpdateRobotNode(k_, pose, t);
  // The magic grasp holds without touch.
  if (!learning && !ctx_.privileges.Has(Privilege::kGrasp)) WatchHold(k_, p_, ctx_.robot, obs, t);
  if (place_person_ && !learning) {
    place_person_ = false;
    Node& person = k_.graph.mutable_node(k_.person);
    person.position_W = k_.caller ? k_.caller->palm_W : Eigen::Vector3d(pose.x_m, pose.y_m, 0);
    person.stamp_s = t;
    const NodeId room =
        k_.caller ? RoomNodeAt(k_.graph, k_.caller->palm_W.head<2>()) : *k_.graph.RoomOf(k_.robot);
    k_.graph.RemoveEdgesFrom(EdgeKind::kIn, k_.person);
    k_.graph.SetEdge(EdgeKind::kIn, k_.person, room, 1.0, t);
  }
  if (!k_.map.complete) k_.grid.MarkKnown(pose.position(), robot_.base_radius_m);
  SeeObstacles(ctx_, obs, pose);
  if (k_.detect_pending) {
    k_.detect_pending = false;  // the frame asked for comes with this tick, or never
    if (obs.rgbd) FindTables(ctx_, obs, pose, t);
  }
  // The executive: the plan's first action, through its behaviour.
  return executive_.Tick(obs, dt);
}

}  // namespace seekbench::planning
