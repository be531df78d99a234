#include "scenes/mjcf_writer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "scenes/catalog.h"
#include "scenes/object_geometry.h"
#include "scenes/people.h"
#include "scenes/texture.h"

namespace seekbench::scenes {
namespace {

using robots::CollisionBits;
using robots::GeomGroups;

std::string StaticBits(int group = GeomGroups::kScenery) {
  return "contype=\"" + std::to_string(CollisionBits::kStaticType) + "\" conaffinity=\"" +
         std::to_string(CollisionBits::kStaticAffinity) + "\" group=\"" + std::to_string(group) +
         "\"";
}

std::string Rgba(const Eigen::Vector3f& c, double a = 1.0) {
  std::ostringstream os;
  os << "rgba=\"" << c.x() << " " << c.y() << " " << c.z() << " " << a << "\"";
  return os.str();
}

// Each table is its own static body, so the body-level broadphase prunes it for objects and
// the robot far away (geoms directly in the world body are tested against every free body).
void WriteTable(std::ostream& os, const Table& t) {
  const std::string bits = StaticBits();
  os << "  <body name=\"table_" << t.name << "\" pos=\"" << t.pose.x_m << " " << t.pose.y_m
     << " 0\" euler=\"0 0 " << t.pose.yaw_rad << "\">\n";
  const double top_z = t.height_m - 0.5 * t.top_thickness_m, leg_h = t.height_m - t.top_thickness_m;
  if (t.round) {
    // The disc is drawn (and seen by rays) but not collided: a cylinder rests objects on one
    // contact that wanders. Objects stand on the inscribed square, a box, where they are put.
    const double r = 0.5 * t.length_m, a = r / std::sqrt(2.0);
    os << "    <geom name=\"table_" << t.name << "_disc\" type=\"cylinder\" pos=\"0 0 " << top_z
       << "\" size=\"" << r << " " << 0.5 * t.top_thickness_m << "\" " << Rgba(t.rgb)
       << " contype=\"0\" conaffinity=\"0\" group=\"" << GeomGroups::kScenery << "\"/>\n"
       << "    <geom name=\"table_" << t.name << "_top\" type=\"box\" pos=\"0 0 " << top_z
       << "\" size=\"" << a << " " << a << " " << 0.5 * t.top_thickness_m << "\" "
       << StaticBits(GeomGroups::kCollisionProxy) << "/>\n"
       << "    <geom name=\"table_" << t.name << "_leg0\" type=\"cylinder\" pos=\"0 0 "
       << 0.5 * leg_h << "\" size=\"0.05 " << 0.5 * leg_h << "\" " << Rgba(t.rgb * 0.8f) << " "
       << bits << "/>\n"
       << "    <geom name=\"table_" << t.name
       << "_foot\" type=\"cylinder\" pos=\"0 0 0.015\" size=\"" << 0.2 * t.length_m << " 0.015\" "
       << Rgba(t.rgb * 0.8f) << " " << bits << "/>\n"
       << "  </body>\n";
    return;
  }
  os << "    <geom name=\"table_" << t.name << "_top\" type=\"box\" pos=\"0 0 " << top_z
     << "\" size=\"" << 0.5 * t.length_m << " " << 0.5 * t.width_m << " " << 0.5 * t.top_thickness_m
     << "\" " << Rgba(t.rgb) << " " << bits << "/>\n";
  for (int i = 0; i < 4; ++i) {
    const double u = (i & 1 ? 1 : -1) * (0.5 * t.length_m - 0.06);
    const double v = (i & 2 ? 1 : -1) * (0.5 * t.width_m - 0.06);
    os << "    <geom name=\"table_" << t.name << "_leg" << i << "\" type=\"cylinder\" pos=\"" << u
       << " " << v << " " << 0.5 * leg_h << "\" size=\"0.025 " << 0.5 * leg_h << "\" "
       << Rgba(t.rgb * 0.8f) << " " << bits << "/>\n";
  }
  os << "  </body>\n";
}

std::string Num(double x) {
  std::ostringstream os;
  os << std::setprecision(6) << x;
  return os.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

// A person (scenes/people.h): a kinematic body the episode moves between queries, its geoms
// static scenery to the robot and the objects. Seated, on a chair with the thighs forward and
// the shins down; the forearms reach forward to the palms, a tray with a low rim of thumbs and
// wrists.
void WritePerson(std::ostream& os, const Person& p) {
  using B = PersonBody;
  const std::string bits = StaticBits();
  const std::string skin = "rgba=\"0.85 0.68 0.55 1\"", shirt = "rgba=\"0.3 0.38 0.55 1\"",
                    trousers = "rgba=\"0.22 0.22 0.28 1\"", wood = "rgba=\"0.55 0.4 0.28 1\"";
  const auto geom = [&](const std::string& part, const char* type, const Eigen::Vector3d& pos,
                        const Eigen::Vector3d& size, const std::string& rgba) {
    os << "    <geom name=\"" << p.name << "_" << part << "\" type=\"" << type << "\" pos=\""
       << Vec(pos) << "\" size=\"" << Vec(size) << "\" " << rgba << " " << bits << "/>\n";
  };
  os << "  <body name=\"" << p.name << "\" mocap=\"true\" pos=\"" << p.pose.x_m << " " << p.pose.y_m
     << " 0\" euler=\"0 0 " << p.pose.yaw_rad << "\">\n";
  const double palm_z = B::PalmTop(p.seated) - 0.5 * B::kPalmThickness;
  double hip_z = 0.0;
  if (p.seated) {
    const double seat = B::kSeatHeight;
    hip_z = seat;
    geom("chair_seat", "box", {-0.05, 0, seat - 0.03}, {0.23, 0.23, 0.03}, wood);
    geom("chair_back", "box", {-0.26, 0, seat + 0.2}, {0.02, 0.22, 0.23}, wood);
    geom("chair_legs", "box", {-0.05, 0, 0.5 * (seat - 0.06)}, {0.2, 0.2, 0.5 * (seat - 0.06)},
         wood);
    geom("thighs", "box", {0.18, 0, seat + 0.06}, {0.2, 0.16, 0.06}, trousers);
    geom("shins", "box", {0.36, 0, 0.5 * seat}, {0.05, 0.15, 0.5 * seat}, trousers);
  } else {
    hip_z = 0.9;
    geom("legs", "cylinder", {0, 0, 0.5 * hip_z}, {0.16, 0.5 * hip_z, 0}, trousers);
  }
  const double shoulder_z = hip_z + 0.55, head_r = 0.11;
  geom("torso", "cylinder", {0, 0, 0.5 * (hip_z + shoulder_z)},
       {B::kTorsoRadius, 0.5 * (shoulder_z - hip_z), 0}, shirt);
  geom("head", "sphere", {0, 0, shoulder_z + 0.06 + head_r}, {head_r, 0, 0}, skin);
  // The forearms, from the elbows at the torso's front to the palms.
  const double arm_x0 = 0.5 * B::kTorsoRadius, arm_x1 = B::kHandsForward - B::kHandsHalfDepth;
  for (int side = -1; side <= 1; side += 2) {
    geom(side < 0 ? "forearm_right" : "forearm_left", "box",
         {0.5 * (arm_x0 + arm_x1), side * (B::kHandsHalfWidth - 0.04), palm_z},
         {0.5 * (arm_x1 - arm_x0), 0.04, 0.035}, shirt);
  }
  geom("palms", "box", {B::kHandsForward, 0, palm_z},
       {B::kHandsHalfDepth, B::kHandsHalfWidth, 0.5 * B::kPalmThickness}, skin);
  const double rim_z = B::PalmTop(p.seated) + 0.5 * B::kRimHeight, rim = 0.006;
  // The heels of the hands on the body's side; the side toward the robot is open for its arm.
  geom("wrists", "box", {B::kHandsForward - B::kHandsHalfDepth + rim, 0, rim_z},
       {rim, B::kHandsHalfWidth, 0.5 * B::kRimHeight}, skin);
  for (int side = -1; side <= 1; side += 2) {
    geom(side < 0 ? "thumb_right" : "thumb_left", "box",
         {B::kHandsForward, side * (B::kHandsHalfWidth - rim), rim_z},
         {B::kHandsHalfDepth, rim, 0.5 * B::kRimHeight}, skin);
  }
  os << "  </body>\n";
}

// The centre of mass of uniformly dense collision primitives, in the body frame.
Eigen::Vector3d CentreOfMass(const ObjectGeometry& g) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double volume = 0;
  for (const auto& c : g.collision) {
    const double v = c.type == "box" ? 8 * c.size.prod()
                     : c.type == "sphere"
                         ? 4.0 / 3 * M_PI * std::pow(c.size.x(), 3)
                         : M_PI * c.size.x() * c.size.x() * (2 * c.size.y() + 4.0 / 3 * c.size.x());
    sum += v * c.pos;
    volume += v;
  }
  return volume > 0 ? Eigen::Vector3d(sum / volume) : Eigen::Vector3d::Zero();
}

// An object's collision primitives as MuJoCo custom numeric data, for a kinematic object's
// carrier: per primitive type (0 box, 1 sphere, 2 capsule), pos (3), quat (4), size (3),
// friction.
void WriteCollisionData(std::ostream& os, const std::string& name, const ObjectInstance& o,
                        const ObjectGeometry& g) {
  os << "  <numeric name=\"" << name << "_col\" data=\"";
  for (std::size_t k = 0; k < g.collision.size(); ++k) {
    const CollisionPrimitive& c = g.collision[k];
    const Eigen::Quaterniond& q = c.quat;
    os << (k ? " " : "")
       << (c.type == "box"      ? 0
           : c.type == "sphere" ? 1
                                : 2)
       << " " << Vec(c.pos) << " " << Num(q.w()) << " " << Num(q.x()) << " " << Num(q.y()) << " "
       << Num(q.z()) << " " << Vec(c.size) << " " << Num(o.friction);
  }
  os << "\"/>\n";
}

// An object: a body with a textured visual mesh, its mesh and texture in `assets` and their
// entries in `asset_xml`. A free body has primitive collision geoms; a kinematic (mocap) one
// has none: its primitives go into `custom_xml` for the carrier that simulates it.
void WriteObject(std::ostream& os, std::ostream& asset_xml, std::ostream& custom_xml,
                 MjcfModel* model, int i, const ObjectInstance& o, const ObjectGeometry& g,
                 bool kinematic) {
  const std::string name = "obj_" + std::to_string(i);
  model->assets[name + ".msh"] = ToMsh(g.visual);
  model->assets[name + ".tex"] = ToMujocoTexture(g.texture_rgb, kTextureWidth, kTextureHeight);
  asset_xml << "  <mesh name=\"" << name << "\" file=\"" << name << ".msh\"/>\n"
            << "  <texture name=\"" << name << "\" type=\"2d\" file=\"" << name << ".tex\"/>\n"
            << "  <material name=\"" << name << "\" texture=\"" << name
            << "\" specular=\"0.15\" shininess=\"0.3\"/>\n";
  const double h = o.size_m.z();
  const double m = o.mass_kg;
  const Eigen::Vector3d& d = o.size_m;
  os << "  <body name=\"" << name << "\" pos=\"" << o.position_W.x() << " " << o.position_W.y()
     << " " << o.position_W.z() + 0.5 * h + 0.001 << "\" euler=\"0 0 " << o.yaw_rad << "\""
     << (kinematic ? " mocap=\"true\">\n" : ">\n    <freejoint name=\"" + name + "_free\"/>\n")
     << "    <inertial pos=\"" << Vec(CentreOfMass(g)) << "\" mass=\"" << m << "\" diaginertia=\""
     << m * (d.y() * d.y() + h * h) / 12 << " " << m * (d.x() * d.x() + h * h) / 12 << " "
     << m * (d.x() * d.x() + d.y() * d.y()) / 12 << "\"/>\n";
  os << "    <geom name=\"" << name << "_vis\" type=\"mesh\" mesh=\"" << name << "\" material=\""
     << name << "\" contype=\"0\" conaffinity=\"0\" group=\"" << GeomGroups::kObjectVisual
     << "\"/>\n";
  if (kinematic) WriteCollisionData(custom_xml, name, o, g);
  for (std::size_t k = 0; k < (kinematic ? 0 : g.collision.size()); ++k) {
    const CollisionPrimitive& c = g.collision[k];
    const Eigen::Quaterniond& q = c.quat;
    os << "    <geom name=\"" << name << "_col" << k << "\" type=\"" << c.type << "\" pos=\""
       << Vec(c.pos) << "\" quat=\"" << Num(q.w()) << " " << Num(q.x()) << " " << Num(q.y()) << " "
       << Num(q.z()) << "\" size=\"" << Vec(c.size) << "\" contype=\"" << CollisionBits::kObjectType
       << "\" conaffinity=\"" << CollisionBits::kObjectAffinity << "\" group=\""
       << GeomGroups::kCollisionProxy << "\" friction=\"" << Num(o.friction) << " 0.01 0.001\"/>\n";
  }
  os << "  </body>\n";
}

// A carrier: a free body with `geoms` spare collision geoms (disabled; given an object's
// shapes at run time), parked far below the floor until it first carries an object.
void WriteCarrier(std::ostream& os, int k, int geoms) {
  const std::string name = "carrier_" + std::to_string(k);
  os << "  <body name=\"" << name << "\" pos=\"" << 0.3 * k << " 0 -50\">\n"
     << "    <freejoint name=\"" << name << "_free\"/>\n"
     << "    <inertial pos=\"0 0 0\" mass=\"0.3\" diaginertia=\"0.0005 0.0005 0.0005\"/>\n";
  for (int j = 0; j < geoms; ++j) {
    os << "    <geom name=\"" << name << "_" << j
       << "\" type=\"box\" size=\"0.01 0.01 0.01\" friction=\"1 0.01 0.001\" contype=\"0\" "
          "conaffinity=\"0\" group=\""
       << GeomGroups::kCollisionProxy << "\"/>\n";
  }
  os << "  </body>\n";
}

}  // namespace

MjcfModel ToMjcf(const SceneSpec& spec, const robots::ShellyParams& robot, const MjcfOptions& opt) {
  MjcfModel model;
  std::ostringstream os, assets, custom;
  os << std::setprecision(9);
  std::vector<ObjectGeometry> geometry;
  std::size_t max_prims = 1;
  for (const auto& o : spec.objects) {
    geometry.push_back(BuildObjectGeometry(FindCategory(o.category), o));
    max_prims = std::max(max_prims, geometry.back().collision.size());
  }
  const bool kinematic = opt.object_carriers >= 0;
  const int dynamic =
      kinematic ? std::min<int>(opt.object_carriers, static_cast<int>(spec.objects.size()))
                : static_cast<int>(spec.objects.size());
  // Contact and constraint buffers sized from the scene (DESIGN.md): the robot brushing
  // furniture makes a few dozen contacts; a simulated object touches its table with at most
  // three primitives, four contacts each. MuJoCo 2.2 allocates dense njmax x njmax matrices,
  // so oversizing costs memory and compile time.
  int ncon = 48;
  if (kinematic) {
    ncon += 12 * dynamic;
  } else {
    for (const auto& g : geometry)
      ncon += 4 * std::min<int>(3, static_cast<int>(g.collision.size()));
  }
  os << "<mujoco model=\"" << spec.name << "\">\n"
     << "<compiler angle=\"radian\" inertiafromgeom=\"auto\" autolimits=\"true\"/>\n"
     << "<option timestep=\"" << opt.timestep_s
     << "\" integrator=\"Euler\" solver=\"CG\" "
        "cone=\"elliptic\" impratio=\"10\" noslip_iterations=\"4\"/>\n"
     << "<size nconmax=\"" << ncon << "\" njmax=\"" << 4 * ncon + 64 << "\"/>\n"
     << "<statistic extent=\"" << kModelExtent_m << "\" center=\"" << spec.footprint.center().x()
     << " " << spec.footprint.center().y() << " 1\"/>\n"
     << "<visual>\n  <global offwidth=\"" << std::max(opt.offscreen_width, 64) << "\" offheight=\""
     << std::max(opt.offscreen_height, 64) << "\"/>\n"
     << "  <map znear=\"" << kZnear_m / kModelExtent_m << "\" zfar=\"" << kZfar_m / kModelExtent_m
     << "\"/>\n  <quality shadowsize=\"" << (opt.shadows ? 2048 : 0) << "\"/>\n"
     << "  <headlight ambient=\"" << Vec(Eigen::Vector3d::Constant(0.35 * opt.light_scale))
     << "\" diffuse=\"" << Vec(Eigen::Vector3d::Constant(0.4 * opt.light_scale))
     << "\" specular=\"0 0 0\"/>\n"
     << "</visual>\n"
     << "<worldbody>\n";
  const Rect& f = spec.footprint;
  os << "  <light name=\"ceiling\" directional=\"true\" pos=\"" << f.center().x() << " "
     << f.center().y() << " 3\" dir=\"" << Vec(opt.light_dir) << "\" diffuse=\""
     << Vec(Eigen::Vector3d::Constant(0.5 * opt.light_scale)) << "\" castshadow=\""
     << (opt.shadows ? "true" : "false") << "\"/>\n";
  os << "  <geom name=\"floor\" type=\"plane\" pos=\"" << f.center().x() << " " << f.center().y()
     << " 0\" size=\"" << 0.5 * f.width() + 1 << " " << 0.5 * f.depth() + 1
     << " 0.1\" rgba=\"0.5 0.5 0.5 1\" " << StaticBits() << "/>\n";
  for (const auto& r : spec.rooms) {
    os << "  <geom name=\"floor_" << r.name << "\" type=\"box\" pos=\"" << r.rect.center().x()
       << " " << r.rect.center().y() << " 0.0005\" size=\"" << 0.5 * r.rect.width() << " "
       << 0.5 * r.rect.depth() << " 0.0005\" " << Rgba(r.floor_rgb)
       << " contype=\"0\" conaffinity=\"0\" group=\"0\"/>\n";
  }
  for (std::size_t i = 0; i < spec.walls.size(); ++i) {
    const Wall& w = spec.walls[i];
    const Eigen::Vector2d mid = 0.5 * (w.a + w.b), ab = w.b - w.a;
    os << "  <body name=\"wall_" << i << "\" pos=\"" << mid.x() << " " << mid.y()
       << " 0\" euler=\"0 0 " << std::atan2(ab.y(), ab.x()) << "\">\n    <geom name=\"wall_" << i
       << "\" type=\"box\" pos=\"0 0 " << 0.5 * w.height_m << "\" size=\""
       << 0.5 * ab.norm() + 0.5 * w.thickness_m << " " << 0.5 * w.thickness_m << " "
       << 0.5 * w.height_m << "\" rgba=\"0.93 0.92 0.88 1\" " << StaticBits() << "/>\n  </body>\n";
  }
  for (const auto& t : spec.tables) WriteTable(os, t);
  for (const auto& fu : spec.furniture) {
    os << "  <body name=\"furniture_" << fu.name << "\" pos=\"" << fu.pose.x_m << " " << fu.pose.y_m
       << " 0\" euler=\"0 0 " << fu.pose.yaw_rad << "\">\n    <geom name=\"furniture_" << fu.name
       << "\" type=\"box\" pos=\"0 0 " << 0.5 * fu.height_m << "\" size=\"" << 0.5 * fu.length_m
       << " " << 0.5 * fu.width_m << " " << 0.5 * fu.height_m << "\" " << Rgba(fu.rgb) << " "
       << StaticBits() << "/>\n  </body>\n";
  }
  for (const auto& h : spec.hazards) {
    os << "  <body name=\"hazard_" << h.name << "\" pos=\"" << h.pose.x_m << " " << h.pose.y_m
       << " 0\" euler=\"0 0 " << h.pose.yaw_rad << "\">\n";
    if (h.kind == Hazard::Kind::kPerson) {
      const double r = 0.5 * h.length_m, head = 0.11;
      os << "    <geom name=\"hazard_" << h.name << "\" type=\"cylinder\" pos=\"0 0 "
         << 0.5 * (h.height_m - 2 * head) << "\" size=\"" << r << " "
         << 0.5 * (h.height_m - 2 * head) << "\" rgba=\"0.25 0.3 0.5 1\" " << StaticBits()
         << "/>\n    <geom name=\"hazard_" << h.name << "_head\" type=\"sphere\" pos=\"0 0 "
         << h.height_m - head << "\" size=\"" << head << "\" rgba=\"0.85 0.68 0.55 1\" "
         << StaticBits() << "/>\n";
    } else {
      const char* rgba =
          h.kind == Hazard::Kind::kClosedDoor ? "0.62 0.45 0.3 1" : "0.72 0.58 0.38 1";
      os << "    <geom name=\"hazard_" << h.name << "\" type=\"box\" pos=\"0 0 " << 0.5 * h.height_m
         << "\" size=\"" << 0.5 * h.length_m << " " << 0.5 * h.width_m << " " << 0.5 * h.height_m
         << "\" rgba=\"" << rgba << "\" " << StaticBits() << "/>\n";
    }
    os << "  </body>\n";
  }
  for (const auto& p : spec.people) WritePerson(os, p);
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    WriteObject(os, assets, custom, &model, static_cast<int>(i), spec.objects[i], geometry[i],
                kinematic);
  }
  for (int k = 0; k < (kinematic ? dynamic : 0); ++k) {
    WriteCarrier(os, k, static_cast<int>(max_prims));
  }
  // A fixed top-down camera that frames the whole footprint at 4:3.
  const double fovy_deg = 50.0;
  const double half = std::max(0.5 * f.depth(), 0.5 * f.width() * 0.75) + 0.3;
  const double cam_h = half / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  os << "  <camera name=\"overview\" pos=\"" << f.center().x() << " " << f.center().y() << " "
     << cam_h << "\" xyaxes=\"1 0 0 0 1 0\" fovy=\"" << fovy_deg << "\"/>\n";
  {
    // A three-quarter view from the footprint's south-west, looking at its centre.
    const Eigen::Vector3d c(f.center().x(), f.center().y(), 0.5);
    const double span = std::max(f.width(), f.depth());
    const Eigen::Vector3d eye(f.x0_m - 0.15 * f.width(), f.y0_m - 0.35 * f.depth(), 0.75 * span);
    const Eigen::Vector3d fwd = (c - eye).normalized();
    const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(fwd);
    os << "  <camera name=\"three_quarter\" pos=\"" << eye.x() << " " << eye.y() << " " << eye.z()
       << "\" xyaxes=\"" << right.x() << " " << right.y() << " " << right.z() << " " << up.x()
       << " " << up.y() << " " << up.z() << "\" fovy=\"50\"/>\n";
  }
  os << robots::ShellyBodyMjcf(robot);
  os << "</worldbody>\n<actuator>\n"
     << robots::ShellyActuatorMjcf(robot) << "</actuator>\n<sensor>\n"
     << robots::ShellySensorMjcf() << "</sensor>\n</mujoco>\n";
  // The assets go before the world body.
  std::string xml = os.str();
  const std::size_t at = xml.find("<worldbody>");
  xml.insert(at, "<asset>\n" + assets.str() + "</asset>\n" +
                     (custom.str().empty() ? "" : "<custom>\n" + custom.str() + "</custom>\n"));
  model.xml = std::move(xml);
  return model;
}

std::string WriteMjcfFiles(const MjcfModel& model, const std::string& dir,
                           const std::string& xml_name) {
  std::filesystem::create_directories(dir);
  // The scene's file last: whoever finds it finds every asset it names.
  for (const auto& [name, bytes] : model.assets) WriteFileAtomically(dir + "/" + name, bytes);
  WriteFileAtomically(dir + "/" + xml_name, model.xml);
  return dir + "/" + xml_name;
}

}  // namespace seekbench::scenes
