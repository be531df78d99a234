#include "sim/resting_objects.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/geometry2d.h"
#include "robots/shelly.h"

namespace seekbench::sim {
namespace {

bool StartsWith(const char* name, const char* prefix) {
  return name && std::strncmp(name, prefix, std::strlen(prefix)) == 0;
}

constexpr int kPrimitiveFields = 12;  // type, pos 3, quat 4, size 3, friction (mjcf_writer)

}  // namespace

RestingObjects::RestingObjects(mjModel* m, mjData* d) : m_(m), d_(d) {
  for (int b = 1; b < m_->nbody; ++b) {
    const char* name = mj_id2name(m_, mjOBJ_BODY, b);
    if (StartsWith(name, "carrier_") && m_->body_jntnum[b] == 1) {
      Carrier c;
      c.body = b;
      c.qpos = m_->jnt_qposadr[m_->body_jntadr[b]];
      c.dof = m_->jnt_dofadr[m_->body_jntadr[b]];
      for (int g = m_->body_geomadr[b]; g < m_->body_geomadr[b] + m_->body_geomnum[b]; ++g)
        c.geoms.push_back(g);
      carriers_.push_back(c);
    } else if (StartsWith(name, "obj_") && m_->body_mocapid[b] >= 0) {
      Object o;
      o.body = b;
      o.mocap = m_->body_mocapid[b];
      for (int g = m_->body_geomadr[b]; g < m_->body_geomadr[b] + m_->body_geomnum[b]; ++g)
        o.visuals.push_back(g);
      const int n = mj_name2id(m_, mjOBJ_NUMERIC, (std::string(name) + "_col").c_str());
      if (n < 0 || m_->numeric_size[n] % kPrimitiveFields != 0) {
        throw std::runtime_error(std::string("model: kinematic object '") + name +
                                 "' has no collision data '" + name + "_col'");
      }
      const mjtNum* x = m_->numeric_data + m_->numeric_adr[n];
      for (int k = 0; k < m_->numeric_size[n]; k += kPrimitiveFields, x += kPrimitiveFields) {
        Primitive p;
        p.type = x[0] == 0 ? mjGEOM_BOX : x[0] == 1 ? mjGEOM_SPHERE : mjGEOM_CAPSULE;
        std::copy(x + 1, x + 4, p.pos);
        std::copy(x + 4, x + 8, p.quat);
        mju_normalize4(p.quat);
        std::copy(x + 8, x + 11, p.size);
        p.friction = x[11];
        o.primitives.push_back(p);
      }
      objects_.push_back(o);
    }
  }
  active_ = !objects_.empty() && !carriers_.empty();
  // A carrier takes objects whose centre of mass is off its origin, so its mass matrix is not
  // diagonal: it must not be "simple" (MuJoCo's shortcut for diagonal bodies), nor counted in
  // runs of simple dofs.
  for (const auto& c : carriers_) m_->body_simple[c.body] = 0;
  for (int i = m_->nv - 1; i >= 0; --i) {
    const bool simple = m_->body_simple[m_->dof_bodyid[i]];
    m_->dof_simplenum[i] = simple ? 1 + (i + 1 < m_->nv ? m_->dof_simplenum[i + 1] : 0) : 0;
  }
  for (auto& c : carriers_) Park(&c);
}

void RestingObjects::Park(Carrier* c) {
  c->object = -1;
  for (int g : c->geoms) m_->geom_contype[g] = m_->geom_conaffinity[g] = 0;
  // It stays where it is: anywhere else it would overlap other bodies in the broadphase's
  // sweep (parking 12 carriers in a row below the floor cost 3 us a step each).
  std::fill(d_->qvel + c->dof, d_->qvel + c->dof + 6, 0.0);
  std::fill(d_->qfrc_applied + c->dof, d_->qfrc_applied + c->dof + 6, 0.0);
}

void RestingObjects::Take(int object, int carrier) {
  Object& o = objects_[object];
  Carrier& c = carriers_[carrier];
  if (o.primitives.size() > c.geoms.size()) {
    throw std::runtime_error("model: carriers have fewer geoms than an object has primitives");
  }
  // The carrier becomes the object: its collision primitives, mass and pose.
  for (std::size_t j = 0; j < c.geoms.size(); ++j) {
    const int g = c.geoms[j];
    if (j >= o.primitives.size()) {
      m_->geom_contype[g] = m_->geom_conaffinity[g] = 0;
      continue;
    }
    const Primitive& p = o.primitives[j];
    m_->geom_type[g] = p.type;
    std::copy(p.size, p.size + 3, m_->geom_size + 3 * g);
    std::copy(p.pos, p.pos + 3, m_->geom_pos + 3 * g);
    std::copy(p.quat, p.quat + 4, m_->geom_quat + 4 * g);
    m_->geom_sameframe[g] = 0;  // the compiler set 1: the spare geom sat at the body origin
    m_->geom_friction[3 * g] = p.friction;
    m_->geom_rbound[g] = p.type == mjGEOM_BOX      ? mju_norm3(p.size)
                         : p.type == mjGEOM_SPHERE ? p.size[0]
                                                   : p.size[0] + p.size[1];
    m_->geom_contype[g] = robots::CollisionBits::kObjectType;
    m_->geom_conaffinity[g] = robots::CollisionBits::kObjectAffinity;
  }
  m_->body_mass[c.body] = m_->body_mass[o.body];
  std::copy(m_->body_inertia + 3 * o.body, m_->body_inertia + 3 * o.body + 3,
            m_->body_inertia + 3 * c.body);
  std::copy(m_->body_ipos + 3 * o.body, m_->body_ipos + 3 * o.body + 3, m_->body_ipos + 3 * c.body);
  std::copy(m_->body_iquat + 4 * o.body, m_->body_iquat + 4 * o.body + 4,
            m_->body_iquat + 4 * c.body);
  m_->body_sameframe[c.body] = 0;  // the centre of mass is off the body origin
  // The constraint solver scales contacts by the inverse inertia at qpos0 (mj_setConst); for
  // a lone free body it is 1/m for translation and the mean of 1/I for rotation.
  const mjtNum* I = m_->body_inertia + 3 * c.body;
  const mjtNum inv_m = 1.0 / m_->body_mass[c.body], inv_i = (1 / I[0] + 1 / I[1] + 1 / I[2]) / 3;
  m_->body_invweight0[2 * c.body] = inv_m;
  m_->body_invweight0[2 * c.body + 1] = inv_i;
  for (int k = 0; k < 6; ++k) m_->dof_invweight0[c.dof + k] = k < 3 ? inv_m : inv_i;
  std::copy(d_->mocap_pos + 3 * o.mocap, d_->mocap_pos + 3 * o.mocap + 3, d_->qpos + c.qpos);
  std::copy(d_->mocap_quat + 4 * o.mocap, d_->mocap_quat + 4 * o.mocap + 4, d_->qpos + c.qpos + 3);
  std::fill(d_->qvel + c.dof, d_->qvel + c.dof + 6, 0.0);
  std::fill(d_->qfrc_applied + c.dof, d_->qfrc_applied + c.dof + 6, 0.0);
  o.carrier = carrier;
  c.object = object;
}

void RestingObjects::Release(int object) {
  Object& o = objects_[object];
  Carrier& c = carriers_[o.carrier];
  std::copy(d_->qpos + c.qpos, d_->qpos + c.qpos + 3, d_->mocap_pos + 3 * o.mocap);
  std::copy(d_->qpos + c.qpos + 3, d_->qpos + c.qpos + 7, d_->mocap_quat + 4 * o.mocap);
  mju_normalize4(d_->mocap_quat + 4 * o.mocap);
  o.carrier = -1;
  Park(&c);
}

void RestingObjects::Update(const Robot& robot, double clearance_m) {
  if (!active_) return;
  const int n = static_cast<int>(objects_.size());
  std::vector<char> near(n);
  std::vector<double> to_gripper(n);
  for (int i = 0; i < n; ++i) {
    const Object& o = objects_[i];
    const mjtNum* p =
        o.carrier >= 0 ? d_->qpos + carriers_[o.carrier].qpos : d_->mocap_pos + 3 * o.mocap;
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    double to_arm = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : robot.arm) {
      to_arm = std::min(to_arm, DistanceToSegment(x, a, b));
    }
    to_gripper[i] = robot.arm.empty() ? 0.0 : (x - robot.arm.back().second).norm();
    near[i] =
        !o.held && (o.wake || clearance_m <= 0 ||
                    (x.head<2>() - robot.base_xy).norm() < robot.base_radius_m + clearance_m ||
                    to_arm < clearance_m);
  }
  // Rest first, so carriers freed here can take objects the robot now approaches.
  for (int i = 0; i < n; ++i) {
    const Object& o = objects_[i];
    if (o.carrier < 0 || near[i]) continue;
    const Carrier& c = carriers_[o.carrier];
    double speed = 0;
    for (int k = 0; k < 6; ++k) speed = std::max(speed, std::abs(d_->qvel[c.dof + k]));
    if (speed < 1e-3) Release(i);
  }
  // Near objects without a carrier, closest to the gripper first (index breaks ties).
  std::vector<int> waiting;
  for (int i = 0; i < n; ++i) {
    if (near[i] && objects_[i].carrier < 0) waiting.push_back(i);
  }
  std::stable_sort(waiting.begin(), waiting.end(),
                   [&](int a, int b) { return to_gripper[a] < to_gripper[b]; });
  uncarried_ = 0;
  for (int i : waiting) {
    const auto free = std::find_if(carriers_.begin(), carriers_.end(),
                                   [](const Carrier& c) { return c.object < 0; });
    if (free == carriers_.end()) {
      ++uncarried_;
      continue;
    }
    Take(i, static_cast<int>(free - carriers_.begin()));
    objects_[i].wake = false;
  }
}

void RestingObjects::Follow(const Object& o, const Carrier& c) {
  const mjtNum* x = d_->xpos + 3 * c.body;
  const mjtNum* q = d_->xquat + 4 * c.body;
  std::copy(x, x + 3, d_->mocap_pos + 3 * o.mocap);
  std::copy(q, q + 4, d_->mocap_quat + 4 * o.mocap);
  // What renderers and rays read now, before the next step's kinematics.
  std::copy(x, x + 3, d_->xpos + 3 * o.body);
  std::copy(q, q + 4, d_->xquat + 4 * o.body);
  std::copy(d_->xmat + 9 * c.body, d_->xmat + 9 * c.body + 9, d_->xmat + 9 * o.body);
  for (int g : o.visuals) {
    mju_rotVecMat(d_->geom_xpos + 3 * g, m_->geom_pos + 3 * g, d_->xmat + 9 * c.body);
    mju_addTo3(d_->geom_xpos + 3 * g, x);
    mjtNum gq[4];
    mju_mulQuat(gq, q, m_->geom_quat + 4 * g);
    mju_quat2Mat(d_->geom_xmat + 9 * g, gq);
  }
}

void RestingObjects::Sync() {
  if (!active_) return;
  for (const auto& c : carriers_) {
    if (c.object >= 0) {
      Follow(objects_[c.object], c);
    } else {
      // Parked: held against gravity where it is.
      std::fill(d_->qvel + c.dof, d_->qvel + c.dof + 6, 0.0);
      d_->qfrc_applied[c.dof + 2] = -m_->body_mass[c.body] * m_->opt.gravity[2];
    }
  }
}

int RestingObjects::CarriedObjectBody(int body) const {
  for (const auto& c : carriers_) {
    if (c.body == body) return c.object >= 0 ? objects_[c.object].body : -1;
  }
  return -1;
}

RestingObjects::Object* RestingObjects::Find(int object_body) {
  for (auto& o : objects_) {
    if (o.body == object_body) return &o;
  }
  return nullptr;
}

void RestingObjects::Remove(int object_body, const Eigen::Vector3d& position_W) {
  Object* o = Find(object_body);
  if (!o) return;
  if (o->carrier >= 0) {
    Park(&carriers_[o->carrier]);
    o->carrier = -1;
  }
  o->held = false;
  for (int k = 0; k < 3; ++k) d_->mocap_pos[3 * o->mocap + k] = position_W[k];
}

void RestingObjects::Hold(int object_body, bool held) {
  Object* o = Find(object_body);
  if (!o) return;
  if (held && o->carrier >= 0) Release(static_cast<int>(o - objects_.data()));
  o->wake = o->held && !held;
  o->held = held;
}

void RestingObjects::Place(int object_body, const mjtNum pos[3], const mjtNum quat[4]) {
  Object* o = Find(object_body);
  if (!o || o->carrier >= 0) return;
  std::copy(pos, pos + 3, d_->mocap_pos + 3 * o->mocap);
  std::copy(quat, quat + 4, d_->mocap_quat + 4 * o->mocap);
}

int RestingObjects::resting() const {
  int n = 0;
  for (const auto& o : objects_) n += o.carrier < 0;
  return n;
}

int RestingObjects::carried() const {
  int n = 0;
  for (const auto& o : objects_) n += o.carrier >= 0;
  return n;
}

}  // namespace seekbench::sim
