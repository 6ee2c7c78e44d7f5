#pragma once
// MuJoCo's joint-space terms that Bullet's articulated-body solve lacks, added to a btMultiBody
// exactly (docs/physics.md, "Armature, implicit damping and soft limits"). Internal to the physics
// layer: it includes Bullet.
//
// 1. Armature, and implicit damping. MuJoCo adds armature to the diagonal of the joint-space
//    inertia, M + A with A = diag(a) (a geared rotor's reflected inertia, with no reaction on any
//    other joint); its Euler integrator also puts h * damping there. Every velocity change Bullet
//    makes to a multibody in one substep is M^-1 applied to a generalised force: the smooth step
//    h M^-1 (tau - C(q, v)) of the articulated-body solve, and the constraint solver's response
//    M^-1 J^T to a unit impulse of each row (contacts, friction). Left-multiplying each by
//        K = (M + A)^-1 M = (I + M^-1 A)^-1
//    turns it into (M + A)^-1 times the same force. The rows' effective masses 1 / (J (M+A)^-1 J^T)
//    follow from the mapped responses, so the solver enforces the same constraints on the heavier
//    system. M^-1's columns come from btMultiBody::calcAccelerationDeltasMultiDof, the joint-space
//    response Bullet itself uses, at the substep's configuration.
// 2. Soft joint limits. MuJoCo's limits are soft constraints (solref 0.02 1, solimp 0.9 0.95
//    0.001, its defaults and the reference scenes' values): a violated limit row r with
//    A_r = J (M+A)^-1 J^T gets a force f >= 0 from (A + R) f = a_ref - J a0, with
//    R = A_r (1 - d) / d, a_ref = -b v - k d pos, the impedance d(pos) of solimp, and a0 the
//    smooth acceleration. They replace Bullet's hard limit constraints; the violated rows of one
//    substep are solved together, before Bullet's contacts (MuJoCo solves both in one problem).
#include <memory>
#include <utility>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace sb::physics {

// One dof's terms. index: into the multibody's velocity vector (6 + dof offset).
struct JointSpaceDof {
  int index = -1;
  int link = -1;          // Bullet link of the dof's joint
  double diagonal = 0.0;  // armature (+ h * damping when implicit), kg m^2 | kg
  bool limited = false;   // soft limit in [lower, upper]
  double lower = 0.0, upper = 0.0;
};

// MuJoCo's soft-constraint parameters for joint limits (its defaults).
struct SoftLimitParams {
  double timeconst = 0.02, dampratio = 1.0;       // solref
  double dmin = 0.9, dmax = 0.95, width = 0.001;  // solimp
  double midpoint = 0.5, power = 2.0;             // solimp
};

class JointSpaceTerms {
 public:
  JointSpaceTerms(btMultiBody* body, std::vector<JointSpaceDof> dofs, double substep,
                  const SoftLimitParams& limits = {});

  // Before the smooth step: remembers the positions and velocities it starts from.
  void BeginSubstep();
  // After btMultiBodyDynamicsWorld::solveExternalForces (which leaves M^-1's factors for this
  // configuration cached in the multibody): computes K, replaces the smooth step's velocity
  // change dv with K dv, then adds the soft limits' impulses.
  void CorrectSmoothStep();
  // After the solver's setup: maps each row's response to unit impulse through K and rescales
  // the row's effective mass, right-hand sides and constraint mixing to match.
  void CorrectRows(btMultiBodyConstraintArray* rows, btMultiBodyJacobianData* data);

  bool has_diagonal() const { return has_diagonal_; }

 private:
  double Impedance(double pos) const;
  void ApplySoftLimits();
  // M = sum over links of m J_v^T J_v + J_w^T I J_w, from the links' world frames of this
  // configuration (btMultiBody::forwardKinematics' cache): one pass, where M^-1's columns by
  // the articulated-body solve cost one pass per dof.
  void ComputeMassMatrix();
  // (M + A)^-1 e for the dof dofs_[d] (the moving block).
  void WeightedColumn(int d, Eigen::Ref<Eigen::VectorXd> out);

  btMultiBody* body_;
  std::vector<JointSpaceDof> dofs_;
  double h_;
  SoftLimitParams soft_;
  bool has_diagonal_ = false;
  int size_;   // 6 + number of dofs: Bullet's velocity vectors
  int first_;  // first velocity that can move: 6 with a fixed base (its 6 stay zero), else 0
  int n_;      // size_ - first_: the block K acts on
  Eigen::VectorXd unit_, v0_, q0_, dv_, column_;
  Eigen::MatrixXd minv_cols_;  // (n_ x dofs): per dof in dofs_, the moving block of M^-1 e_index
  Eigen::MatrixXd b_, k_;      // (n_ x n_)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  // why: with a fixed base and one-dof joints, M itself is cheaper than n articulated-body
  // passes; K = (M + A)^-1 M and (M + A)^-1 then come from one Cholesky factorisation
  bool mass_matrix_path_ = false;
  Eigen::MatrixXd mass_, mass_plus_;  // (n_ x n_)
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd unit_n_;
  // soft limits: the violated rows of one substep (sized once)
  struct LimitRow {
    int dof;
    double sign, pos;
  };
  std::vector<LimitRow> rows_;
  Eigen::MatrixXd w_, g_;
  Eigen::VectorXd rhs_, f_;
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
};

// A multibody world whose substep applies the joint-space terms to the smooth step.
class JointSpaceDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void SetTerms(JointSpaceTerms* terms) { terms_ = terms; }
  void solveConstraints(btContactSolverInfo& info) override;

 private:
  JointSpaceTerms* terms_ = nullptr;
};

// The multibody solver with every row mapped through the terms' K after its setup.
class JointSpaceConstraintSolver : public btMultiBodyConstraintSolver {
 public:
  void SetTerms(JointSpaceTerms* terms) { terms_ = terms; }
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug_drawer) override;

 private:
  JointSpaceTerms* terms_ = nullptr;
};

}  // namespace sb::physics
