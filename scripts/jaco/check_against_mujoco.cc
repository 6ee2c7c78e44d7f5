// Checks robots/jaco/jaco.urdf against the authors' MuJoCo model, both loaded by MuJoCo 2.2.2.
//
// Prints Markdown tables: per body mass, centre of mass and inertia (ours vs reference), body
// world poses at qpos = 0 and at seeded random joint configurations, joint axes, ranges and
// damping, the hand point (tasks.md 1.6 and 6), the collision extents per link (our primitives
// vs the reference meshes' convex hulls), and the finger closing angle on a 0.06 m cube.
// Exits 1 if a check fails (mass or inertia relative error > 1e-6, pose error > 1e-6, hand point
// error > 5 mm, finger contact angle of ours off the reference's by more than 0.05 rad).
//
// Not part of the CMake build (it links libmujoco, which the project does not use). Build and
// run from the repository root:
//   g++ -O2 -std=c++17 scripts/jaco/check_against_mujoco.cc -lmujoco -o /tmp/check
//   /tmp/check ../shared/reference/mjcf robots/jaco/jaco.urdf
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mujoco_load.h"

namespace {

using Vec3 = std::array<double, 3>;

constexpr const char* kArmBodies[] = {
    "jaco_link_base",     "jaco_link_1",       "jaco_link_2",    "jaco_link_3",
    "jaco_link_4",        "jaco_link_5",       "jaco_link_hand", "jaco_link_finger_1",
    "jaco_link_finger_2", "jaco_link_finger_3"};
constexpr const char* kJoints[] = {
    "jaco_joint_1",        "jaco_joint_2",        "jaco_joint_3",
    "jaco_joint_4",        "jaco_joint_5",        "jaco_joint_6",
    "jaco_joint_finger_1", "jaco_joint_finger_2", "jaco_joint_finger_3"};
// Reference mesh geoms whose centres make the hand point, and our frames standing for them.
constexpr const char* kHandGeoms[] = {"jaco_link_hand", "jaco_link_finger_1", "jaco_link_finger_2",
                                      "jaco_link_finger_3"};
constexpr const char* kHandFrames[] = {"hand_point_hand", "hand_point_finger_1",
                                       "hand_point_finger_2", "hand_point_finger_3"};
constexpr int kNumArmJoints = 9;
constexpr double kFingerMax = 0.698132;  // rad
constexpr double kCubeHalf = 0.03;       // m, the Pick/Catch cube

int failures = 0;

void Expect(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("**FAIL**: %s\n\n", what.c_str());
  }
}

int Id(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    std::fprintf(stderr, "object '%s' missing from a model\n", name);
    std::exit(2);
  }
  return id;
}

// Full inertia matrix of body b about its COM, in the body frame (3x3 row-major).
std::array<double, 9> BodyInertia(const mjModel* m, int b) {
  mjtNum r[9];
  mju_quat2Mat(r, m->body_iquat + 4 * b);
  std::array<double, 9> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        out[3 * i + j] += r[3 * i + k] * m->body_inertia[3 * b + k] * r[3 * j + k];
  return out;
}

double MaxAbsDiff(const double* a, const double* b, int n) {
  double e = 0;
  for (int i = 0; i < n; ++i) e = std::max(e, std::fabs(a[i] - b[i]));
  return e;
}

// Sets the 9 arm/finger joints of model m (by name) to q.
void SetJoints(const mjModel* m, mjData* d, const std::array<double, kNumArmJoints>& q) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  for (int i = 0; i < kNumArmJoints; ++i)
    d->qpos[m->jnt_qposadr[Id(m, mjOBJ_JOINT, kJoints[i])]] = q[i];
  mj_kinematics(m, d);
}

Vec3 RefHandPoint(const mjModel* m, const mjData* d) {
  Vec3 p{};
  for (const char* g : kHandGeoms)
    for (int k = 0; k < 3; ++k) p[k] += d->geom_xpos[3 * Id(m, mjOBJ_GEOM, g) + k] / 4;
  return p;
}

Vec3 OurHandPoint(const mjModel* m, const mjData* d) {
  Vec3 p{};
  for (const char* b : kHandFrames)
    for (int k = 0; k < 3; ++k) p[k] += d->xpos[3 * Id(m, mjOBJ_BODY, b) + k] / 4;
  return p;
}

double Dist(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Which collision elements of each URDF link are capsules (skillbridge:shape="capsule"), in
// file order, which is MuJoCo's geom order within the body. MuJoCo reads them as cylinders.
std::map<std::string, std::vector<bool>> CapsuleFlags(const std::string& urdf_path) {
  std::ifstream in(urdf_path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::map<std::string, std::vector<bool>> out;
  size_t pos = 0;
  while ((pos = text.find("<link name=\"", pos)) != std::string::npos) {
    const size_t name_begin = pos + 12;
    const std::string name = text.substr(name_begin, text.find('"', name_begin) - name_begin);
    const size_t end = std::min(text.find("</link>", pos), text.find("<joint", pos));
    size_t c = pos;
    while ((c = text.find("<collision", c)) != std::string::npos && c < end) {
      const size_t close = text.find('>', c);
      out[name].push_back(text.substr(c, close - c).find("capsule") != std::string::npos);
      c = close;
    }
    pos = name_begin;
  }
  return out;
}

// Points on the surface of geom g in its body frame: box corners, cylinder rims, capsule caps,
// or mesh vertices. Enough for bounding boxes and for vertex-in-cube contact tests.
std::vector<Vec3> GeomPoints(const mjModel* m, int g, bool capsule) {
  std::vector<Vec3> local;
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      for (int i = 0; i < 8; ++i)
        local.push_back(
            {(i & 1 ? 1 : -1) * s[0], (i & 2 ? 1 : -1) * s[1], (i & 4 ? 1 : -1) * s[2]});
      break;
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      for (int e = -1; e <= 1; e += 2)
        for (int i = 0; i < 64; ++i)
          for (int j = 0; j <= (capsule ? 16 : 0); ++j) {
            const double a = 2 * M_PI * i / 64, el = capsule ? M_PI / 2 * j / 16 : 0;
            local.push_back({s[0] * std::cos(a) * std::cos(el), s[0] * std::sin(a) * std::cos(el),
                             e * (s[1] + s[0] * std::sin(el))});
          }
      break;
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      for (int v = 0; v < m->mesh_vertnum[id]; ++v) {
        const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[id] + v);
        local.push_back({p[0], p[1], p[2]});
      }
      break;
    }
    default:
      break;
  }
  std::vector<Vec3> out;
  for (const Vec3& p : local) {
    mjtNum res[3];
    mju_rotVecQuat(res, p.data(), m->geom_quat + 4 * g);
    out.push_back({res[0] + m->geom_pos[3 * g], res[1] + m->geom_pos[3 * g + 1],
                   res[2] + m->geom_pos[3 * g + 2]});
  }
  return out;
}

void PrintMassTable(const mjModel* ref, const mjModel* our, const char* ref_name) {
  std::printf("### Mass and inertia (reference: %s)\n\n", ref_name);
  std::printf(
      "| body | mass ref (kg) | mass ours | COM ref (m) | COM err | max inertia err (kg m^2) "
      "| rel |\n|---|---|---|---|---|---|---|\n");
  for (const char* name : kArmBodies) {
    const int br = Id(ref, mjOBJ_BODY, name), bo = Id(our, mjOBJ_BODY, name);
    const auto ir = BodyInertia(ref, br), io = BodyInertia(our, bo);
    double inorm = 0;
    for (double v : ir) inorm = std::max(inorm, std::fabs(v));
    const double ierr = MaxAbsDiff(ir.data(), io.data(), 9);
    const double cerr = MaxAbsDiff(ref->body_ipos + 3 * br, our->body_ipos + 3 * bo, 3);
    const double merr = std::fabs(ref->body_mass[br] - our->body_mass[bo]) / ref->body_mass[br];
    std::printf("| %s | %.9g | %.9g | (%.6g, %.6g, %.6g) | %.1e | %.1e | %.1e |\n", name,
                ref->body_mass[br], our->body_mass[bo], ref->body_ipos[3 * br],
                ref->body_ipos[3 * br + 1], ref->body_ipos[3 * br + 2], cerr, ierr, ierr / inorm);
    // jaco.xml's <inertial> values have 6 significant digits; its base lacks the pedestal.
    const bool compiled = std::string(ref_name) == "jaco_pick.xml";
    if (compiled || std::string(name) != "jaco_link_base") {
      const double tol = compiled ? 1e-6 : 1e-5;
      Expect(merr < tol && cerr < (compiled ? 1e-9 : 1e-6) && ierr / inorm < tol,
             std::string("mass/inertia of ") + name + " vs " + ref_name);
    }
  }
  std::printf("\n");
}

void PrintJointTable(const mjModel* ref, const mjModel* our) {
  std::printf(
      "### Joints\n\n| joint | type | limited | range ref | range ours | damping ref/ours "
      "| armature ref |\n|---|---|---|---|---|---|---|\n");
  for (const char* name : kJoints) {
    const int jr = Id(ref, mjOBJ_JOINT, name), jo = Id(our, mjOBJ_JOINT, name);
    std::printf("| %s | %s | %d / %d | [%g, %g] | [%g, %g] | %g / %g | %g |\n", name,
                our->jnt_type[jo] == mjJNT_HINGE ? "hinge" : "other", ref->jnt_limited[jr],
                our->jnt_limited[jo], ref->jnt_range[2 * jr], ref->jnt_range[2 * jr + 1],
                our->jnt_range[2 * jo], our->jnt_range[2 * jo + 1],
                ref->dof_damping[ref->jnt_dofadr[jr]], our->dof_damping[our->jnt_dofadr[jo]],
                ref->dof_armature[ref->jnt_dofadr[jr]]);
    Expect(our->jnt_type[jo] == mjJNT_HINGE && ref->jnt_limited[jr] == our->jnt_limited[jo] &&
               MaxAbsDiff(ref->jnt_range + 2 * jr, our->jnt_range + 2 * jo, 2) < 1e-9 &&
               std::fabs(ref->dof_damping[ref->jnt_dofadr[jr]] -
                         our->dof_damping[our->jnt_dofadr[jo]]) < 1e-12,
           std::string("joint ") + name);
  }
  std::printf(
      "\n(armature, gears and control ranges are skillbridge extensions MuJoCo's URDF "
      "reader ignores; scripts/jaco/check_with_loader.cc checks them with skillbridge's "
      "loader.)\n\n");
}

// Max pose errors over all arm bodies and joint axes for configuration q.
struct PoseErr {
  double pos = 0, rot = 0, axis = 0, anchor = 0;
  Vec3 hand_ref{}, hand_ours{};
};

PoseErr ComparePoses(const mjModel* ref, mjData* dr, const mjModel* our, mjData* dd,
                     const std::array<double, kNumArmJoints>& q) {
  SetJoints(ref, dr, q);
  SetJoints(our, dd, q);
  PoseErr e;
  for (const char* name : kArmBodies) {
    const int br = Id(ref, mjOBJ_BODY, name), bo = Id(our, mjOBJ_BODY, name);
    e.pos = std::max(e.pos, MaxAbsDiff(dr->xpos + 3 * br, dd->xpos + 3 * bo, 3));
    e.rot = std::max(e.rot, MaxAbsDiff(dr->xmat + 9 * br, dd->xmat + 9 * bo, 9));
  }
  for (const char* name : kJoints) {
    const int jr = Id(ref, mjOBJ_JOINT, name), jo = Id(our, mjOBJ_JOINT, name);
    e.axis = std::max(e.axis, MaxAbsDiff(dr->xaxis + 3 * jr, dd->xaxis + 3 * jo, 3));
    e.anchor = std::max(e.anchor, MaxAbsDiff(dr->xanchor + 3 * jr, dd->xanchor + 3 * jo, 3));
  }
  e.hand_ref = RefHandPoint(ref, dr);
  e.hand_ours = OurHandPoint(our, dd);
  return e;
}

void PrintPoseTables(const mjModel* ref, const mjModel* our, const char* ref_name) {
  mjData* dr = mj_makeData(ref);
  mjData* dd = mj_makeData(our);
  std::printf("### Body world positions at qpos = 0 (reference: %s)\n\n", ref_name);
  std::printf(
      "| body | ref xpos (m) | ours xpos | max err pos | max err xmat |\n|---|---|---|---|---|\n");
  SetJoints(ref, dr, {});
  SetJoints(our, dd, {});
  for (const char* name : kArmBodies) {
    const int br = Id(ref, mjOBJ_BODY, name), bo = Id(our, mjOBJ_BODY, name);
    std::printf("| %s | (%.6f, %.6f, %.6f) | (%.6f, %.6f, %.6f) | %.1e | %.1e |\n", name,
                dr->xpos[3 * br], dr->xpos[3 * br + 1], dr->xpos[3 * br + 2], dd->xpos[3 * bo],
                dd->xpos[3 * bo + 1], dd->xpos[3 * bo + 2],
                MaxAbsDiff(dr->xpos + 3 * br, dd->xpos + 3 * bo, 3),
                MaxAbsDiff(dr->xmat + 9 * br, dd->xmat + 9 * bo, 9));
  }
  std::printf(
      "\n### Forward kinematics at seeded random configurations (mt19937 seed 20190429; arm "
      "joints U(-pi, pi), fingers U(0, 0.698132))\n\n");
  std::printf(
      "| config | max body pos err (m) | max xmat err | max joint axis err | max joint anchor "
      "err (m) | hand point ref (m) | hand point err (m) |\n|---|---|---|---|---|---|---|\n");
  std::mt19937 rng(20190429);
  std::uniform_real_distribution<double> arm(-M_PI, M_PI), finger(0.0, kFingerMax);
  for (int c = 0; c <= 6; ++c) {
    std::array<double, kNumArmJoints> q{};
    if (c > 0)
      for (int i = 0; i < kNumArmJoints; ++i) q[i] = i < 6 ? arm(rng) : finger(rng);
    const PoseErr e = ComparePoses(ref, dr, our, dd, q);
    const double herr = Dist(e.hand_ref, e.hand_ours);
    std::printf("| %s | %.1e | %.1e | %.1e | %.1e | (%.5f, %.5f, %.5f) | %.1e |\n",
                c == 0 ? "zero" : ("random " + std::to_string(c)).c_str(), e.pos, e.rot, e.axis,
                e.anchor, e.hand_ref[0], e.hand_ref[1], e.hand_ref[2], herr);
    Expect(e.pos < 1e-6 && e.rot < 1e-6 && e.axis < 1e-6 && e.anchor < 1e-6 && herr < 1e-6,
           "forward kinematics, config " + std::to_string(c));
  }
  SetJoints(ref, dr, {});
  SetJoints(our, dd, {});
  const Vec3 h = OurHandPoint(our, dd);
  const Vec3 spec{0.39632, 0.23454, 0.28153};
  std::printf(
      "\nHand point at qpos = 0: ours (%.6f, %.6f, %.6f), tasks.md (0.39632, 0.23454, "
      "0.28153), distance %.2e m.\n\n",
      h[0], h[1], h[2], Dist(h, spec));
  Expect(Dist(h, spec) < 5e-3, "hand point at zero pose");
  const int base_geom = Id(ref, mjOBJ_GEOM, "jaco_link_base");
  const int base_point = Id(our, mjOBJ_BODY, "base_point");
  std::printf(
      "Base mesh centre (Catch throw aim): ref (%.6g, %.6g, %.6g), ours base_point "
      "(%.6g, %.6g, %.6g).\n\n",
      dr->geom_xpos[3 * base_geom], dr->geom_xpos[3 * base_geom + 1],
      dr->geom_xpos[3 * base_geom + 2], dd->xpos[3 * base_point], dd->xpos[3 * base_point + 1],
      dd->xpos[3 * base_point + 2]);
  Expect(MaxAbsDiff(dr->geom_xpos + 3 * base_geom, dd->xpos + 3 * base_point, 3) < 1e-9,
         "base_point");
  mj_deleteData(dr);
  mj_deleteData(dd);
}

void PrintExtentTable(const mjModel* ref, const mjModel* our, const std::string& urdf) {
  const auto caps = CapsuleFlags(urdf);
  std::printf(
      "### Collision extents in link frames (m): reference mesh (convex hull) vs our "
      "primitives\n\n| link | ref lo | ref hi | ours lo | ours hi |\n|---|---|---|---|---|\n");
  for (const char* name : kArmBodies) {
    const int br = Id(ref, mjOBJ_BODY, name), bo = Id(our, mjOBJ_BODY, name);
    Vec3 lr{1, 1, 1}, hr{-1, -1, -1}, lo{1, 1, 1}, ho{-1, -1, -1};
    for (int g = 0; g < ref->ngeom; ++g)
      if (ref->geom_bodyid[g] == br && ref->geom_type[g] == mjGEOM_MESH)
        for (const Vec3& p : GeomPoints(ref, g, false))
          for (int k = 0; k < 3; ++k) lr[k] = std::min(lr[k], p[k]), hr[k] = std::max(hr[k], p[k]);
    int index = 0;
    for (int g = 0; g < our->ngeom; ++g) {
      if (our->geom_bodyid[g] != bo) continue;
      const auto it = caps.find(name);
      const bool capsule =
          it != caps.end() && index < static_cast<int>(it->second.size()) && it->second[index];
      ++index;
      if (std::string(name) == "jaco_link_base" && capsule) continue;  // pedestal, not the mesh
      for (const Vec3& p : GeomPoints(our, g, capsule))
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), ho[k] = std::max(ho[k], p[k]);
    }
    std::printf(
        "| %s | (%.4f, %.4f, %.4f) | (%.4f, %.4f, %.4f) | (%.4f, %.4f, %.4f) | (%.4f, "
        "%.4f, %.4f) |\n",
        name, lr[0], lr[1], lr[2], hr[0], hr[1], hr[2], lo[0], lo[1], lo[2], ho[0], ho[1], ho[2]);
  }
  std::printf("\n(The base row leaves out the pedestal capsule, identical in both models.)\n\n");
}

// Separating-axis test: do the oriented box (centre c, rotation r columns = axes, half sizes h)
// and the axis-aligned cube of half size a at the origin overlap?
bool BoxHitsCube(const Vec3& c, const mjtNum r[9], const mjtNum h[3], double a) {
  std::vector<Vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 u[3];
  for (int i = 0; i < 3; ++i) u[i] = {r[i], r[3 + i], r[6 + i]};
  for (int i = 0; i < 3; ++i) axes.push_back(u[i]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 e{i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0};
      axes.push_back({e[1] * u[j][2] - e[2] * u[j][1], e[2] * u[j][0] - e[0] * u[j][2],
                      e[0] * u[j][1] - e[1] * u[j][0]});
    }
  for (const Vec3& n : axes) {
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-9) continue;
    const double dist = std::fabs(c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) / len;
    double rad_cube = a * (std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2])) / len;
    double rad_box = 0;
    for (int i = 0; i < 3; ++i)
      rad_box += h[i] * std::fabs(u[i][0] * n[0] + u[i][1] * n[1] + u[i][2] * n[2]) / len;
    if (dist > rad_cube + rad_box) return false;
  }
  return true;
}

// Pose of the cube in the hand frame for the pinch test: axis-aligned with the hand frame,
// centred on the hand point's x and y (zero pose), `drop` metres below the palm's lowest point.
struct CubePlacement {
  const char* label;
  bool centred;  // true: centred between the finger bases (x = -0.002, y = 0) instead
  double drop;   // gap between the palm's lowest point and the cube's top face (m)
};

// Does our finger (body fb of model m, data d) touch the cube (centre cube_h in the hand frame)?
bool OurFingerHitsCube(const mjModel* m, const mjData* d, int hand, int fb, const Vec3& cube_h) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != fb || m->geom_type[g] != mjGEOM_BOX) continue;
    mjtNum dp[3] = {d->geom_xpos[3 * g] - d->xpos[3 * hand],
                    d->geom_xpos[3 * g + 1] - d->xpos[3 * hand + 1],
                    d->geom_xpos[3 * g + 2] - d->xpos[3 * hand + 2]};
    mjtNum c[3], r[9];
    mju_mulMatTVec(c, d->xmat + 9 * hand, dp, 3, 3);
    mju_mulMatTMat(r, d->xmat + 9 * hand, d->geom_xmat + 9 * g, 3, 3, 3);
    if (BoxHitsCube({c[0] - cube_h[0], c[1] - cube_h[1], c[2] - cube_h[2]}, r, m->geom_size + 3 * g,
                    kCubeHalf))
      return true;
  }
  return false;
}

// Does the reference finger mesh geom touch the reference's own cube ("box", placed by the
// caller)? MuJoCo's convex-hull collision, counting only contacts with distance <= 0.
bool RefFingerHitsCube(const mjModel* m, mjData* d, int finger_geom) {
  const int box = Id(m, mjOBJ_GEOM, "box");
  mj_fwdPosition(m, d);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (((c.geom1 == box && c.geom2 == finger_geom) ||
         (c.geom2 == box && c.geom1 == finger_geom)) &&
        c.dist <= 0)
      return true;
  }
  return false;
}

// Closes all three fingers together and reports, per finger, the first angle at which it
// touches a 0.06 m cube held below the palm; our boxes vs the reference meshes' convex hulls.
void PrintPinch(const mjModel* ref, const mjModel* our) {
  mjData* dr = mj_makeData(ref);
  mjData* dd = mj_makeData(our);
  SetJoints(our, dd, {});
  const int hand_o = Id(our, mjOBJ_BODY, "jaco_link_hand");
  const int hand_r = Id(ref, mjOBJ_BODY, "jaco_link_hand");
  const Vec3 hp = OurHandPoint(our, dd);
  mjtNum rel[3] = {hp[0] - dd->xpos[3 * hand_o], hp[1] - dd->xpos[3 * hand_o + 1],
                   hp[2] - dd->xpos[3 * hand_o + 2]};
  mjtNum hp_hand[3];
  mju_mulMatTVec(hp_hand, dd->xmat + 9 * hand_o, rel, 3, 3);
  double palm_low = 0;
  for (int g = 0; g < ref->ngeom; ++g)
    if (ref->geom_bodyid[g] == hand_r)
      for (const Vec3& p : GeomPoints(ref, g, false)) palm_low = std::min(palm_low, p[2]);
  std::printf(
      "### Pinching a 0.06 m cube\n\nThe cube is axis-aligned with the hand frame, centred "
      "on the hand point's x, y (hand frame, zero pose: (%.4f, %.4f, %.4f)) or, \"centred\", "
      "between the finger bases (x -0.002, y 0); the palm's "
      "lowest point is at z = %.4f. All three fingers close together from 0; the table "
      "gives the first angle (rad, 0.001 steps) at which each finger touches the cube "
      "(reference: MuJoCo's convex-hull collision of the finger mesh with the cube, "
      "distance <= 0; ours: exact box-box overlap).\n\n| cube placement | finger | "
      "reference | ours |\n|---|---|---|---|\n",
      hp_hand[0], hp_hand[1], hp_hand[2], palm_low);
  const CubePlacement placements[] = {{"hand point x, y; top 1 mm below the palm", false, 0.001},
                                      {"hand point x, y; top 20 mm below the palm", false, 0.020},
                                      {"centred; top 1 mm below the palm", true, 0.001},
                                      {"centred; top 10 mm below the palm", true, 0.010},
                                      {"centred; top 20 mm below the palm", true, 0.020}};
  // midpoint of the finger-1 base and the finger-2/3 base pair (hand frame, tasks.md 5.3)
  const double centre_x = (-0.03978 + 0.03569) / 2;
  for (const CubePlacement& pl : placements) {
    const Vec3 cube_h{pl.centred ? centre_x : hp_hand[0], pl.centred ? 0.0 : hp_hand[1],
                      palm_low - pl.drop - kCubeHalf};
    for (int f = 0; f < 3; ++f) {
      const std::string body = std::string("jaco_link_finger_") + std::to_string(f + 1);
      const int fb_o = Id(our, mjOBJ_BODY, body.c_str());
      const int fg_r = Id(ref, mjOBJ_GEOM, body.c_str());
      const int box_jnt = ref->body_jntadr[Id(ref, mjOBJ_BODY, "box")];
      double first[2] = {-1, -1};
      for (int step = 0; step <= 698; ++step) {
        const double qf = step * 0.001;
        std::array<double, kNumArmJoints> q{};
        q[6] = q[7] = q[8] = qf;
        if (first[0] < 0) {
          SetJoints(ref, dr, q);
          // place the reference cube: world pose = hand pose * cube_h
          mjtNum* qp = dr->qpos + ref->jnt_qposadr[box_jnt];
          mjtNum off[3];
          mju_rotVecMat(off, cube_h.data(), dr->xmat + 9 * hand_r);
          for (int k = 0; k < 3; ++k) qp[k] = dr->xpos[3 * hand_r + k] + off[k];
          mju_copy4(qp + 3, dr->xquat + 4 * hand_r);
          if (RefFingerHitsCube(ref, dr, fg_r)) first[0] = qf;
        }
        if (first[1] < 0) {
          SetJoints(our, dd, q);
          if (OurFingerHitsCube(our, dd, hand_o, fb_o, cube_h)) first[1] = qf;
        }
      }
      auto show = [](double a) {
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.3f", a);
        return a < 0 ? std::string("no contact") : std::string(buf);
      };
      std::printf("| %s | %d | %s | %s |\n", pl.label, f + 1, show(first[0]).c_str(),
                  show(first[1]).c_str());
      Expect((first[0] < 0) == (first[1] < 0) &&
                 (first[0] < 0 || std::fabs(first[0] - first[1]) < 0.05),
             std::string(pl.label) + ", finger " + std::to_string(f + 1) + " contact angle");
    }
  }
  std::printf("\n");
  mj_deleteData(dr);
  mj_deleteData(dd);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string ref_dir = argc > 1 ? argv[1] : "../shared/reference/mjcf";
  const std::string urdf = argc > 2 ? argv[2] : "robots/jaco/jaco.urdf";
  mjModel* pick = LoadOrDie(ref_dir + "/jaco_pick.xml");
  mjModel* plain = LoadOrDie(ref_dir + "/jaco.xml");
  mjModel* ours = LoadOrDie(urdf);
  std::printf("## Jaco: %s vs the reference (MuJoCo %d)\n\n", urdf.c_str(), mj_version());
  std::printf(
      "Our model: nq %d, nbody %d (incl. world and %d zero-mass point frames), ngeom %d.\n\n",
      ours->nq, ours->nbody, ours->nbody - 11, ours->ngeom);
  Expect(ours->nq == kNumArmJoints, "nq == 9");
  PrintMassTable(pick, ours, "jaco_pick.xml");
  PrintMassTable(plain, ours, "jaco.xml");
  PrintJointTable(pick, ours);
  PrintPoseTables(pick, ours, "jaco_pick.xml");
  PrintPoseTables(plain, ours, "jaco.xml");
  PrintExtentTable(pick, ours, urdf);
  PrintPinch(pick, ours);
  std::printf("%s (%d failed checks)\n", failures == 0 ? "ALL CHECKS PASSED" : "CHECKS FAILED",
              failures);
  mj_deleteModel(pick);
  mj_deleteModel(plain);
  mj_deleteModel(ours);
  return failures == 0 ? 0 : 1;
}
