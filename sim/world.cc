#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace seekbench::sim {
namespace {

// MuJoCo prints warnings on stdout by default; stdout carries JSON, so send them to stderr.
void WarningToStderr(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

void InstallHandlers() {
  static bool installed = false;
  if (!installed) {
    mju_user_warning = WarningToStderr;
    installed = true;
  }
}

void AddFile(mjVFS* vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(bytes.size())) != 0) {
    mj_deleteVFS(vfs);
    throw std::runtime_error("MuJoCo VFS: cannot add the model file '" + name + "'");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name.c_str())], bytes.data(), bytes.size());
}

mjModel* Compile(const MjcfModel& model) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "seekbench_scene.xml";
  AddFile(vfs.get(), kName, model.xml);
  for (const auto& [name, bytes] : model.assets) AddFile(vfs.get(), name, bytes);
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo could not compile the scene: ") + error);
  return m;
}

}  // namespace

World::World(const std::string& mjcf_xml, const robots::ShellyParams& robot)
    : World(MjcfModel{mjcf_xml, {}}, robot) {}

World::World(const MjcfModel& mjcf, const robots::ShellyParams& robot) : robot_(robot) {
  InstallHandlers();
  m_ = Compile(mjcf);
  d_ = mj_makeData(m_);
  qx_ = JointQpos("base_x");
  qy_ = JointQpos("base_y");
  qyaw_ = JointQpos("base_yaw");
  vx_ = JointDof("base_x");
  vy_ = JointDof("base_y");
  vyaw_ = JointDof("base_yaw");
  a_vx_ = Actuator("base_vx");
  a_vy_ = Actuator("base_vy");
  a_wz_ = Actuator("base_wz");
  a_pan_ = Actuator("head_pan");
  a_tilt_ = Actuator("head_tilt");
  a_laser_ = Actuator("laser_tilt");
  const robots::ArmQ fold = robots::ArmFold(robot_);
  for (const robots::ArmJoint& j : robots::ArmJoints(robot_.arm)) {
    const std::size_t i = a_arm_.size();
    a_arm_.push_back(Actuator(j.name));
    q_arm_.push_back(JointQpos(j.name));
    d_->qpos[q_arm_[i]] = fold[i];
    d_->ctrl[a_arm_[i]] = fold[i];
  }
  a_fl_ = Actuator("finger_left");
  a_fr_ = Actuator("finger_right");
  q_pan_ = JointQpos("head_pan");
  q_tilt_ = JointQpos("head_tilt");
  q_laser_ = JointQpos("laser_tilt");
  q_fl_ = JointQpos("finger_left");
  robot_body_ = mj_name2id(m_, mjOBJ_BODY, "robot");
  floor_geom_ = mj_name2id(m_, mjOBJ_GEOM, "floor");
  gripper_site_ = mj_name2id(m_, mjOBJ_SITE, robots::ShellyNames::kGripperSite);
  const char* links[3] = {"upper_arm", "forearm", "hand"};
  for (int k = 0; k < 3; ++k) {
    arm_bodies_[k] = mj_name2id(m_, mjOBJ_BODY, links[k]);
    if (arm_bodies_[k] < 0)
      throw std::runtime_error(std::string("model has no body '") + links[k] + "'");
  }
  hand_body_ = arm_bodies_[2];
  arm_base_body_ = m_->body_parentid[arm_bodies_[0]];
  finger_bodies_[0] = mj_name2id(m_, mjOBJ_BODY, "finger_left");
  finger_bodies_[1] = mj_name2id(m_, mjOBJ_BODY, "finger_right");
  for (int f = 0; f < 2; ++f) {
    const std::string name =
        std::string(robots::ShellyNames::kTouchPrefix) + (f ? "right" : "left");
    const int sensor = mj_name2id(m_, mjOBJ_SENSOR, name.c_str());
    touch_adr_[f] = sensor >= 0 ? m_->sensor_adr[sensor] : -1;
  }
  resting_ = std::make_unique<RestingObjects>(m_, d_);
  mj_forward(m_, d_);
}

void World::SetSleepRadius(double radius_m) {
  sleep_radius_m_ = radius_m;
  UpdateSleep();
}

int World::sleeping() const { return resting_->resting(); }
int World::carried() const { return resting_->carried(); }
int World::uncarried() const { return resting_->uncarried(); }

void World::UpdateSleep() {
  if (!resting_->active()) return;
  RestingObjects::Robot r;
  r.base_xy = Eigen::Vector2d(d_->xpos[3 * robot_body_], d_->xpos[3 * robot_body_ + 1]);
  r.base_radius_m = robot_.base_radius_m;
  const auto point = [&](const mjtNum* x) { return Eigen::Vector3d(x[0], x[1], x[2]); };
  for (int k = 0; k + 1 < 3; ++k) {
    r.arm.emplace_back(point(d_->xpos + 3 * arm_bodies_[k]),
                       point(d_->xpos + 3 * arm_bodies_[k + 1]));
  }
  r.arm.emplace_back(point(d_->xpos + 3 * arm_bodies_[2]),
                     point(d_->site_xpos + 3 * gripper_site_));
  resting_->Update(r, sleep_radius_m_);
  resting_->Sync();
}

World::~World() {
  resting_.reset();
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int World::JointQpos(const char* name) const {
  const int j = mj_name2id(m_, mjOBJ_JOINT, name);
  if (j < 0) throw std::runtime_error(std::string("model has no joint '") + name + "'");
  return m_->jnt_qposadr[j];
}

int World::JointDof(const char* name) const {
  const int j = mj_name2id(m_, mjOBJ_JOINT, name);
  if (j < 0) throw std::runtime_error(std::string("model has no joint '") + name + "'");
  return m_->jnt_dofadr[j];
}

int World::Actuator(const char* name) const {
  const int a = mj_name2id(m_, mjOBJ_ACTUATOR, name);
  if (a < 0) throw std::runtime_error(std::string("model has no actuator '") + name + "'");
  return a;
}

StepStatus World::Step(int n) {
  static const int kFatal[] = {mjWARN_BADQPOS, mjWARN_BADQVEL,     mjWARN_BADQACC,
                               mjWARN_BADCTRL, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL};
  static const char* kNames[] = {"bad qpos",
                                 "bad qvel",
                                 "bad qacc",
                                 "bad ctrl",
                                 "contact buffer full",
                                 "constraint buffer full"};
  if (!diverged_reason_.empty()) return StepStatus::kDiverged;
  for (int i = 0; i < n; ++i) {
    if (steps_++ % 10 == 0) UpdateSleep();
    const mjtNum before = d_->time;
    mj_step(m_, d_);
    resting_->Sync();
    FollowGripper();
    for (int k = 0; k < 6; ++k) {
      if (d_->warning[kFatal[k]].number > 0) {
        // MuJoCo has reset the state (its time too): the clock goes on from the failed step.
        d_->time = before + m_->opt.timestep;
        diverged_reason_ =
            std::string("sim_diverged: ") + kNames[k] + " at t=" + std::to_string(d_->time) + " s";
        return StepStatus::kDiverged;
      }
    }
  }
  return StepStatus::kOk;
}

void World::SetBasePose(const Pose2& pose) {
  d_->qpos[qx_] = pose.x_m;
  d_->qpos[qy_] = pose.y_m;
  d_->qpos[qyaw_] = pose.yaw_rad;
  d_->qvel[vx_] = d_->qvel[vy_] = d_->qvel[vyaw_] = 0.0;
  mj_forward(m_, d_);
}

Pose2 World::BasePose() const {
  return Pose2{d_->qpos[qx_], d_->qpos[qy_], WrapAngle(d_->qpos[qyaw_])};
}

Eigen::Vector3d World::BaseVelocityWorld() const {
  return {d_->qvel[vx_], d_->qvel[vy_], d_->qvel[vyaw_]};
}

void World::ApplyCommand(const Command& cmd) {
  // The wheel controller turns the base-frame twist into world-frame joint velocities.
  const double yaw = d_->qpos[qyaw_];
  const double c = std::cos(yaw), s = std::sin(yaw);
  d_->ctrl[a_vx_] = c * cmd.vx_mps - s * cmd.vy_mps;
  d_->ctrl[a_vy_] = s * cmd.vx_mps + c * cmd.vy_mps;
  d_->ctrl[a_wz_] = cmd.wz_radps;
  d_->ctrl[a_pan_] = cmd.head_pan_rad;
  d_->ctrl[a_tilt_] = cmd.head_tilt_rad;
  if (cmd.arm_rad.size() == a_arm_.size()) {
    for (std::size_t i = 0; i < a_arm_.size(); ++i) d_->ctrl[a_arm_[i]] = cmd.arm_rad[i];
  }
  const double g = std::clamp(cmd.gripper_m, 0.0, robot_.gripper_max_m);
  d_->ctrl[a_fl_] = g;
  d_->ctrl[a_fr_] = g;
}

void World::SetLaserTiltTarget(double tilt_rad) { d_->ctrl[a_laser_] = tilt_rad; }

JointState World::ReadJoints() const {
  JointState j;
  j.head_pan_rad = d_->qpos[q_pan_];
  j.head_tilt_rad = d_->qpos[q_tilt_];
  j.laser_tilt_rad = d_->qpos[q_laser_];
  for (int q : q_arm_) j.arm_rad.push_back(d_->qpos[q]);
  j.gripper_m = d_->qpos[q_fl_];
  for (int f = 0; f < 2; ++f) {
    if (touch_adr_[f] >= 0) j.finger_touch_n[f] = d_->sensordata[touch_adr_[f]];
  }
  return j;
}

int World::BodyId(const std::string& name) const {
  return mj_name2id(m_, mjOBJ_BODY, name.c_str());
}
int World::GeomId(const std::string& name) const {
  return mj_name2id(m_, mjOBJ_GEOM, name.c_str());
}
int World::CameraId(const std::string& name) const {
  return mj_name2id(m_, mjOBJ_CAMERA, name.c_str());
}

BodyPose World::Body(int body_id) const {
  BodyPose p;
  p.position_W =
      Eigen::Vector3d(d_->xpos[3 * body_id], d_->xpos[3 * body_id + 1], d_->xpos[3 * body_id + 2]);
  const mjtNum* q = d_->xquat + 4 * body_id;
  p.orientation_W = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return p;
}

StepStatus World::Settle(double seconds) {
  Command hold;
  hold.arm_rad = robots::ArmFoldVector(robot_);
  ApplyCommand(hold);
  return Step(static_cast<int>(std::lround(seconds / m_->opt.timestep)));
}

std::vector<std::string> World::RobotContactNames(int grasped_body) const {
  return ContactNames(grasped_body, -1, false);
}

std::vector<std::string> World::ArmContactNames(int grasped_body, int ignored_body) const {
  return ContactNames(grasped_body, ignored_body, true);
}

bool World::IsHandBody(int body) const {
  return body == hand_body_ || body == finger_bodies_[0] || body == finger_bodies_[1];
}

bool World::IsArmBody(int body) const {
  for (; body > 0; body = m_->body_parentid[body]) {
    if (body == arm_base_body_) return true;
  }
  return false;
}

bool World::HandTouches(int body) const {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    if (const int o = resting_->CarriedObjectBody(b1); o >= 0) b1 = o;
    if (const int o = resting_->CarriedObjectBody(b2); o >= 0) b2 = o;
    if (b2 == body) std::swap(b1, b2);
    if (b1 == body && IsHandBody(b2)) return true;
  }
  return false;
}

std::vector<std::string> World::ContactNames(int grasped_body, int ignored_body,
                                             bool arm_only) const {
  std::vector<std::string> names;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool r1 = m_->body_rootid[m_->geom_bodyid[c.geom1]] == robot_body_;
    const bool r2 = m_->body_rootid[m_->geom_bodyid[c.geom2]] == robot_body_;
    if (r1 == r2) continue;
    const int other = r1 ? c.geom2 : c.geom1, mine = r1 ? c.geom1 : c.geom2;
    if (other == floor_geom_) continue;
    int body = m_->geom_bodyid[other];
    const int carried = resting_->CarriedObjectBody(body);
    if (carried >= 0) body = carried;
    const int hand = m_->geom_bodyid[mine];
    if (arm_only && !IsArmBody(hand)) continue;
    if (body == ignored_body) continue;
    if (body == grasped_body && IsHandBody(hand)) continue;
    const char* g = carried >= 0 ? nullptr : mj_id2name(m_, mjOBJ_GEOM, other);
    const char* b = mj_id2name(m_, mjOBJ_BODY, body);
    const char* part = mj_id2name(m_, mjOBJ_GEOM, mine);
    if (!part) part = mj_id2name(m_, mjOBJ_BODY, hand);
    names.push_back(std::string(g   ? g
                                : b ? b
                                    : "geom " + std::to_string(other)) +
                    " (" + (part ? part : "robot") + ")");
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

Eigen::Vector3d World::GripperPositionW() const {
  const mjtNum* x = d_->site_xpos + 3 * gripper_site_;
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

void World::RemoveObject(int index) {
  const int body = BodyId("obj_" + std::to_string(index));
  if (body < 0) throw std::invalid_argument("RemoveObject: no object obj_" + std::to_string(index));
  if (index == attached_index_) DetachFromGripper();
  const Eigen::Vector3d far(-50.0 - 0.5 * index, -50.0, 0.3);
  if (m_->body_mocapid[body] >= 0) {
    resting_->Remove(body, far);
  } else {
    const int j = m_->body_jntadr[body];
    const int q = m_->jnt_qposadr[j], v = m_->jnt_dofadr[j];
    for (int k = 0; k < 3; ++k) d_->qpos[q + k] = far[k];
    for (int k = 0; k < 6; ++k) d_->qvel[v + k] = 0.0;
  }
  mj_forward(m_, d_);
}

std::vector<int> World::ObjectsTouching(int body) const {
  std::vector<int> objects;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    if (b2 == body) std::swap(b1, b2);
    if (b1 != body) continue;
    if (const int o = resting_->CarriedObjectBody(b2); o >= 0) b2 = o;
    const char* name = mj_id2name(m_, mjOBJ_BODY, b2);
    int index = -1;
    if (name && std::sscanf(name, "obj_%d", &index) == 1) objects.push_back(index);
  }
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  return objects;
}

std::vector<std::string> World::ContactNamesBesidesHand(int body) const {
  std::vector<std::string> names;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    int g1 = c.geom1, g2 = c.geom2;
    int b1 = m_->geom_bodyid[g1], b2 = m_->geom_bodyid[g2];
    if (const int o = resting_->CarriedObjectBody(b1); o >= 0) b1 = o;
    if (const int o = resting_->CarriedObjectBody(b2); o >= 0) b2 = o;
    if (b2 == body) std::swap(b1, b2), std::swap(g1, g2);
    if (b1 != body || b2 == body || IsHandBody(m_->geom_bodyid[g2])) continue;
    const char* g = mj_id2name(m_, mjOBJ_GEOM, g2);
    const char* b = mj_id2name(m_, mjOBJ_BODY, b2);
    names.push_back(g ? g : b ? b : "geom " + std::to_string(g2));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

void World::GiveToPerson(int index) {
  const int body = BodyId("obj_" + std::to_string(index));
  if (body < 0) throw std::invalid_argument("GiveToPerson: no object obj_" + std::to_string(index));
  if (index == attached_index_) DetachFromGripper();
  if (m_->body_mocapid[body] < 0) return;
  resting_->Hold(body, true);  // its carrier's pose goes to the kinematic body, and stays
  mj_forward(m_, d_);
}

void World::PlacePerson(const std::string& name, const Pose2& pose) {
  const int body = BodyId(name);
  const int mocap = body >= 0 ? m_->body_mocapid[body] : -1;
  if (mocap < 0) throw std::invalid_argument("PlacePerson: no person body " + name);
  mjtNum* pos = d_->mocap_pos + 3 * mocap;
  mjtNum* quat = d_->mocap_quat + 4 * mocap;
  pos[0] = pose.x_m, pos[1] = pose.y_m, pos[2] = 0.0;
  quat[0] = std::cos(0.5 * pose.yaw_rad), quat[1] = quat[2] = 0.0;
  quat[3] = std::sin(0.5 * pose.yaw_rad);
  mj_forward(m_, d_);
}

namespace {

Eigen::Isometry3d Frame(const mjtNum* x, const mjtNum* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(mat);
  X.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
  return X;
}

}  // namespace

void World::AttachToGripper(int index) {
  const int body = BodyId("obj_" + std::to_string(index));
  if (body < 0) {
    throw std::invalid_argument("AttachToGripper: no object obj_" + std::to_string(index));
  }
  if (attached_index_ >= 0) DetachFromGripper();
  const Eigen::Isometry3d X_WG =
      Frame(d_->site_xpos + 3 * gripper_site_, d_->site_xmat + 9 * gripper_site_);
  const Eigen::Isometry3d X_WO = Frame(d_->xpos + 3 * body, d_->xmat + 9 * body);
  X_GO_ = X_WG.inverse() * X_WO;
  attached_index_ = index;
  attached_body_ = body;
  resting_->Hold(body, true);
  if (m_->body_mocapid[body] < 0) {
    // A free body: it collides with nothing while held (a resting one has no collision geoms).
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] != body) continue;
      attached_collision_.push_back({g, {m_->geom_contype[g], m_->geom_conaffinity[g]}});
      m_->geom_contype[g] = m_->geom_conaffinity[g] = 0;
    }
  }
}

void World::DetachFromGripper() {
  if (attached_body_ < 0) return;
  resting_->Hold(attached_body_, false);
  for (const auto& [g, bits] : attached_collision_) {
    m_->geom_contype[g] = bits.first;
    m_->geom_conaffinity[g] = bits.second;
  }
  attached_collision_.clear();
  attached_index_ = attached_body_ = -1;
}

void World::FollowGripper() {
  if (attached_body_ < 0) return;
  const Eigen::Isometry3d X_WO =
      Frame(d_->site_xpos + 3 * gripper_site_, d_->site_xmat + 9 * gripper_site_) * X_GO_;
  const Eigen::Quaterniond q(X_WO.linear());
  const mjtNum pos[3] = {X_WO.translation().x(), X_WO.translation().y(), X_WO.translation().z()};
  const mjtNum quat[4] = {q.w(), q.x(), q.y(), q.z()};
  if (m_->body_mocapid[attached_body_] >= 0) {
    resting_->Place(attached_body_, pos, quat);
  } else {
    const int j = m_->body_jntadr[attached_body_];
    const int qa = m_->jnt_qposadr[j], va = m_->jnt_dofadr[j];
    std::copy(pos, pos + 3, d_->qpos + qa);
    std::copy(quat, quat + 4, d_->qpos + qa + 3);
    std::fill(d_->qvel + va, d_->qvel + va + 6, 0.0);
  }
}

int World::RobotContacts() const {
  int n = 0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool r1 = m_->body_rootid[m_->geom_bodyid[c.geom1]] == robot_body_;
    const bool r2 = m_->body_rootid[m_->geom_bodyid[c.geom2]] == robot_body_;
    if (r1 == r2) continue;
    if ((r1 ? c.geom2 : c.geom1) == floor_geom_) continue;
    ++n;
  }
  return n;
}

}  // namespace seekbench::sim
