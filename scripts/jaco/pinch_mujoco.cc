// Pinch test in MuJoCo 2.2.2 for the reference model (jaco_pick.xml) and for our URDF's
// geometry, so that the grasp can be judged apart from the physics engine. The same protocol
// as scripts/jaco/check_with_loader.cc (which runs it in skillbridge's Bullet simulation): the
// arm held at qpos = 0 by a PD law on its six arm actuators; a 0.06 m cube centred between the
// finger bases, its top 10 mm below the palm, axis-aligned with the hand; gravity off; the
// three finger actuators at ctrl = +1 from t = 0; the cube's weight (0.216 kg * 9.81 m/s^2,
// world -z) applied to it from t = 0.3 s, three times its weight from t = 1.2 s. Pass: the cube
// within 0.06 m of the hand point (the reference's in_hand test) at t = 2 s.
//
// Our model is read by MuJoCo's URDF reader, saved as MJCF, and given what URDF cannot say to
// MuJoCo: armature 0.01, geom margin 0.001, arm geoms contype 1 / conaffinity 0 (as the
// reference's vizNcoll class), impratio 2, the cube, and the nine motors (gears 50 100 100 50
// 50 50 10 10 10). MuJoCo reads our capsules as cylinders; that changes nothing near the hand.
//
// Not part of the CMake build. From the repository root:
//   g++ -O2 -std=c++17 scripts/jaco/pinch_mujoco.cc -lmujoco -o /tmp/pinch_mujoco
//   /tmp/pinch_mujoco ../shared/reference/mjcf robots/jaco/jaco.urdf
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "mujoco_load.h"

namespace {

constexpr double kCubeHalf = 0.03;    // m
constexpr double kCubeMass = 0.216;   // kg, as the reference compiles its cube
constexpr double kDrop = 0.010;       // m, gap between the palm's lowest point and the cube top
constexpr double kPalmLow = -0.1113;  // m, lowest point of the hand mesh in the hand frame

void ReplaceOnce(std::string* s, const std::string& from, const std::string& to) {
  const size_t at = s->find(from);
  if (at == std::string::npos) {
    std::fprintf(stderr, "saved MJCF lacks '%s'\n", from.c_str());
    std::exit(2);
  }
  s->replace(at, from.size(), to);
}

// Our URDF as MuJoCo reads it, completed into a model comparable to jaco_pick.xml.
mjModel* LoadOurs(const std::string& urdf) {
  mjModel* raw = LoadOrDie(urdf);
  const std::string saved = "/tmp/skillbridge_jaco_pinch_saved.xml";
  char error[1000] = "";
  if (!mj_saveLastXML(saved.c_str(), raw, error, sizeof(error))) {
    std::fprintf(stderr, "mj_saveLastXML: %s\n", error);
    std::exit(2);
  }
  mj_deleteModel(raw);
  std::ifstream in(saved);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  ReplaceOnce(&xml, "<default/>",
              "<option impratio=\"2\"/>\n  <default><joint armature=\"0.01\" damping=\"0.2\"/>"
              "<geom contype=\"1\" conaffinity=\"0\" margin=\"0.001\"/></default>");
  std::string motors;
  const char* joints[] = {"jaco_joint_1",        "jaco_joint_2",        "jaco_joint_3",
                          "jaco_joint_4",        "jaco_joint_5",        "jaco_joint_6",
                          "jaco_joint_finger_1", "jaco_joint_finger_2", "jaco_joint_finger_3"};
  const int gears[] = {50, 100, 100, 50, 50, 50, 10, 10, 10};
  for (int i = 0; i < 9; ++i)
    motors += "    <motor ctrllimited=\"true\" ctrlrange=\"-1 1\" joint=\"" +
              std::string(joints[i]) + "\" gear=\"" + std::to_string(gears[i]) + "\"/>\n";
  ReplaceOnce(&xml, "</worldbody>",
              "  <body name=\"box\" pos=\"0.5 0.2 1.03\">\n"
              "      <geom name=\"box\" contype=\"1\" conaffinity=\"1\" size=\".03 .03 .03\" "
              "type=\"box\" mass=\"0.216\"/>\n"
              "      <joint type=\"free\" armature=\"0\" damping=\"0\"/>\n    </body>\n"
              "  </worldbody>\n  <actuator>\n" +
                  motors + "  </actuator>");
  const std::string full = "/tmp/skillbridge_jaco_pinch_ours.xml";
  std::ofstream(full) << xml;
  return LoadOrDie(full);
}

// Hand point: the reference's four mesh-geom centres, or our four hand_point frames.
void HandPoint(const mjModel* m, const mjData* d, double out[3]) {
  const char* geoms[] = {"jaco_link_hand", "jaco_link_finger_1", "jaco_link_finger_2",
                         "jaco_link_finger_3"};
  const char* frames[] = {"hand_point_hand", "hand_point_finger_1", "hand_point_finger_2",
                          "hand_point_finger_3"};
  out[0] = out[1] = out[2] = 0;
  for (int i = 0; i < 4; ++i) {
    const int g = mj_name2id(m, mjOBJ_GEOM, geoms[i]);
    const double* p =
        g >= 0 ? d->geom_xpos + 3 * g : d->xpos + 3 * mj_name2id(m, mjOBJ_BODY, frames[i]);
    for (int k = 0; k < 3; ++k) out[k] += p[k] / 4;
  }
}

bool Run(const char* label, const mjModel* m_const) {
  mjModel* m = mj_copyModel(nullptr, m_const);
  m->opt.gravity[2] = 0;
  mjData* d = mj_makeData(m);
  const int hand = mj_name2id(m, mjOBJ_BODY, "jaco_link_hand");
  const int box = mj_name2id(m, mjOBJ_BODY, "box");
  const int bq = m->jnt_qposadr[m->body_jntadr[box]];
  int arm_q[9];
  for (int i = 0; i < 9; ++i) {
    const std::string name = i < 6 ? "jaco_joint_" + std::to_string(i + 1)
                                   : "jaco_joint_finger_" + std::to_string(i - 5);
    arm_q[i] = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name.c_str())];
    d->qpos[arm_q[i]] = 0;
  }
  mj_kinematics(m, d);
  const double cube_h[3] = {(-0.03978 + 0.03569) / 2, 0.0, kPalmLow - kDrop - kCubeHalf};
  double off[3];
  mju_rotVecMat(off, cube_h, d->xmat + 9 * hand);
  for (int k = 0; k < 3; ++k) d->qpos[bq + k] = d->xpos[3 * hand + k] + off[k];
  mju_copy4(d->qpos + bq + 3, d->xquat + 4 * hand);
  mj_forward(m, d);
  std::printf(
      "#### %s (cube mass %.3f kg)\n\n| t (s) | fingers (rad) | cube in hand frame (m) | "
      "cube - hand point (m) |\n|---|---|---|---|\n",
      label, m->body_mass[box]);
  double dist = 0;
  for (int k = 0; k <= 1000; ++k) {
    double hp[3];
    HandPoint(m, d, hp);
    dist = 0;
    for (int j = 0; j < 3; ++j) dist += (d->qpos[bq + j] - hp[j]) * (d->qpos[bq + j] - hp[j]);
    dist = std::sqrt(dist);
    if (k % 100 == 0) {
      double rel[3], c_h[3];
      for (int j = 0; j < 3; ++j) rel[j] = d->qpos[bq + j] - d->xpos[3 * hand + j];
      mju_mulMatTVec(c_h, d->xmat + 9 * hand, rel, 3, 3);
      std::printf("| %.1f | %.3f %.3f %.3f | (%.4f, %.4f, %.4f) | %.4f |\n", d->time,
                  d->qpos[arm_q[6]], d->qpos[arm_q[7]], d->qpos[arm_q[8]], c_h[0], c_h[1], c_h[2],
                  dist);
    }
    if (k == 1000) break;
    for (int i = 0; i < 6; ++i)
      d->ctrl[i] = -2.0 * d->qpos[arm_q[i]] - 0.2 * d->qvel[m->jnt_dofadr[i]];
    for (int i = 6; i < 9; ++i) d->ctrl[i] = 1.0;
    const double load = k < 150 ? 0.0 : k < 600 ? 1.0 : 3.0;
    d->xfrc_applied[6 * box + 2] = -load * kCubeMass * 9.81;
    mj_step(m, d);
  }
  const bool ok = dist < 0.06;
  std::printf("\n%s: cube %s the hand at t = 2 s.\n\n", ok ? "PASS" : "**FAIL**",
              ok ? "in" : "out of");
  mj_deleteData(d);
  mj_deleteModel(m);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string ref_dir = argc > 1 ? argv[1] : "../shared/reference/mjcf";
  const std::string urdf = argc > 2 ? argv[2] : "robots/jaco/jaco.urdf";
  mjModel* ref = LoadOrDie(ref_dir + "/jaco_pick.xml");
  mjModel* ours = LoadOurs(urdf);
  std::printf("### Pinch test in MuJoCo %d\n\n", mj_version());
  const bool a = Run("reference jaco_pick.xml (finger meshes)", ref);
  const bool b = Run("our URDF's collision primitives", ours);
  mj_deleteModel(ref);
  mj_deleteModel(ours);
  return a && b ? 0 : 1;
}
