// MuJoCo's armature, implicit damping and soft joint limits on a btMultiBody
// (joint_space_terms.h).
#include "physics/joint_space_terms.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace sb::physics {
namespace {

// MuJoCo's bounds on impedance and its smallest value (mjMINIMP, mjMAXIMP, mjMINVAL).
constexpr double kMinImp = 0.0001, kMaxImp = 0.9999, kMinVal = 1e-15;
constexpr int kMaxSweeps = 200;  // projected Gauss-Seidel on at most a few rows
constexpr int kMaxChain = 64;    // moving joints on one link's path to the base (mass-matrix path)

}  // namespace

JointSpaceTerms::JointSpaceTerms(btMultiBody* body, std::vector<JointSpaceDof> dofs, double substep,
                                 const SoftLimitParams& limits)
    : body_(body),
      dofs_(std::move(dofs)),
      h_(substep),
      soft_(limits),
      size_(6 + body->getNumDofs()),
      first_(body->hasFixedBase() ? 6 : 0),
      n_(size_ - first_) {
  for (const JointSpaceDof& d : dofs_) {
    SB_CHECK(d.index >= 6 && d.index < size_ && d.diagonal >= 0,
             "joint-space terms: bad dof (" << d.index << ", " << d.diagonal << ") for " << size_
                                            << " velocities");
    SB_CHECK(!d.limited || d.lower <= d.upper,
             "joint-space terms: limit " << d.lower << " > " << d.upper);
    has_diagonal_ = has_diagonal_ || d.diagonal > 0;
  }
  const int num_dofs = static_cast<int>(dofs_.size());
  unit_ = Eigen::VectorXd::Zero(size_);
  v0_.resize(n_);
  q0_.resize(num_dofs);
  dv_.resize(n_);
  column_.resize(size_);
  minv_cols_.resize(n_, num_dofs);
  b_.resize(n_, n_);
  k_ = Eigen::MatrixXd::Identity(n_, n_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_);
  mass_matrix_path_ = body->hasFixedBase();
  for (int l = 0; l < body->getNumLinks(); ++l) {
    const btMultibodyLink& link = body->getLink(l);
    mass_matrix_path_ = mass_matrix_path_ && link.m_dofCount <= 1 &&
                        (link.m_jointType == btMultibodyLink::eRevolute ||
                         link.m_jointType == btMultibodyLink::ePrismatic ||
                         link.m_jointType == btMultibodyLink::eFixed);
    int depth = 0;
    for (int k = l; k >= 0; k = body->getLink(k).m_parent) depth += body->getLink(k).m_dofCount;
    mass_matrix_path_ = mass_matrix_path_ && depth <= kMaxChain;
  }
  mass_.resize(n_, n_);
  mass_plus_.resize(n_, n_);
  // why: a factorisation of the identity sizes the storage; Eigen 3.4's LLT(size) leaves its
  // status unset, and moving it into llt_ reads that status (UBSan: invalid enum load)
  llt_.compute(Eigen::MatrixXd::Identity(n_, n_));
  unit_n_ = Eigen::VectorXd::Zero(n_);
  rows_.reserve(2 * dofs_.size());
  w_.resize(n_, 2 * num_dofs);
  g_.resize(2 * num_dofs, 2 * num_dofs);
  rhs_.resize(2 * num_dofs);
  f_.resize(2 * num_dofs);
}

void JointSpaceTerms::BeginSubstep() {
  v0_ = Eigen::Map<const Eigen::VectorXd>(body_->getVelocityVector() + first_, n_);
  for (size_t d = 0; d < dofs_.size(); ++d) q0_[d] = body_->getJointPos(dofs_[d].link);
}

double JointSpaceTerms::Impedance(double pos) const {
  // MuJoCo's getimpedance: a sigmoid of |pos| / width from dmin to dmax, two power curves
  // joined at the midpoint.
  const double dmin = std::clamp(soft_.dmin, kMinImp, kMaxImp);
  const double dmax = std::clamp(soft_.dmax, kMinImp, kMaxImp);
  const double x = std::abs(pos) / std::max(soft_.width, kMinVal);
  if (x >= 1.0) return dmax;
  const double mid = std::clamp(soft_.midpoint, kMinImp, kMaxImp);
  const double p = std::max(1.0, soft_.power);
  double y;
  if (p == 1.0)
    y = x;
  else if (x <= mid)
    y = std::pow(x, p) / std::pow(mid, p - 1.0);
  else
    y = 1.0 - std::pow(1.0 - x, p) / std::pow(1.0 - mid, p - 1.0);
  return std::clamp(dmin + y * (dmax - dmin), kMinImp, kMaxImp);
}

void JointSpaceTerms::ComputeMassMatrix() {
  // why: explicit loops over the few joints on each link's path; Eigen's general products on
  // 3 x n blocks go through its blocked GEMM, which costs more than the sums themselves
  mass_.setZero();
  const int num_links = body_->getNumLinks();
  struct Column {
    int index;
    Eigen::Vector3d w, v;  // the joint's angular and linear COM-velocity Jacobian columns
  };
  Column chain[kMaxChain];
  for (int l = 0; l < num_links; ++l) {
    const btMultibodyLink& link = body_->getLink(l);
    const btTransform& X_WL = link.m_cachedWorldTransform;  // COM frame of the link
    const btVector3 p_l = X_WL.getOrigin();
    int depth = 0;
    for (int k = l; k >= 0; k = body_->getLink(k).m_parent) {
      const btMultibodyLink& joint = body_->getLink(k);
      if (joint.m_dofCount == 0) continue;
      const btMatrix3x3& R = joint.m_cachedWorldTransform.getBasis();
      const btVector3 w = R * joint.getAxisTop(0);
      // the joint's motion at its own COM, carried to this link's COM
      const btVector3 v =
          R * joint.getAxisBottom(0) + w.cross(p_l - joint.m_cachedWorldTransform.getOrigin());
      chain[depth++] = {6 + joint.m_dofOffset - first_, Eigen::Vector3d(w.x(), w.y(), w.z()),
                        Eigen::Vector3d(v.x(), v.y(), v.z())};
    }
    const btMatrix3x3& R = X_WL.getBasis();
    Eigen::Matrix3d rot;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rot(i, j) = R[i][j];
    const Eigen::Vector3d inertia(link.m_inertiaLocal.x(), link.m_inertiaLocal.y(),
                                  link.m_inertiaLocal.z());
    const Eigen::Matrix3d inertia_W = rot * inertia.asDiagonal() * rot.transpose();
    for (int a = 0; a < depth; ++a) {
      const Eigen::Vector3d iw = inertia_W * chain[a].w;
      for (int b = 0; b <= a; ++b) {
        const double m_ab = link.m_mass * chain[a].v.dot(chain[b].v) + iw.dot(chain[b].w);
        mass_(chain[a].index, chain[b].index) += m_ab;
        if (a != b) mass_(chain[b].index, chain[a].index) += m_ab;
      }
    }
  }
}

void JointSpaceTerms::WeightedColumn(int d, Eigen::Ref<Eigen::VectorXd> out) {
  if (mass_matrix_path_) {
    unit_n_[dofs_[d].index - first_] = 1.0;
    out = llt_.solve(unit_n_);
    unit_n_[dofs_[d].index - first_] = 0.0;
  } else {
    out.noalias() = k_ * minv_cols_.col(d);
  }
}

void JointSpaceTerms::CorrectSmoothStep() {
  if (mass_matrix_path_) {
    // K = (M + A)^-1 M, and the Cholesky factors of M + A for the soft limits' columns
    ComputeMassMatrix();
    mass_plus_ = mass_;
    for (const JointSpaceDof& d : dofs_)
      mass_plus_(d.index - first_, d.index - first_) += d.diagonal;
    llt_.compute(mass_plus_);
    if (has_diagonal_) k_ = llt_.solve(mass_);
  } else {
    // M^-1 e_j for every dof with a term (the moving block); B = I + M^-1 A; K = B^-1
    for (size_t d = 0; d < dofs_.size(); ++d) {
      unit_[dofs_[d].index] = 1.0;
      body_->calcAccelerationDeltasMultiDof(unit_.data(), column_.data(), scratch_r_, scratch_v_);
      unit_[dofs_[d].index] = 0.0;
      minv_cols_.col(static_cast<int>(d)) = column_.segment(first_, n_);
    }
    if (has_diagonal_) {
      b_.setIdentity();
      for (size_t d = 0; d < dofs_.size(); ++d)
        if (dofs_[d].diagonal > 0)
          b_.col(dofs_[d].index - first_) +=
              dofs_[d].diagonal * minv_cols_.col(static_cast<int>(d));
      lu_.compute(b_);
      k_ = lu_.inverse();
    }
  }
  if (has_diagonal_) {
    // The smooth step moved the velocities by dv = h M^-1 (tau - C); make it K dv.
    dv_ = Eigen::Map<const Eigen::VectorXd>(body_->getVelocityVector() + first_, n_) - v0_;
    column_.setZero();
    column_.segment(first_, n_).noalias() = k_ * dv_;
    column_.segment(first_, n_) -= dv_;
    body_->applyDeltaVeeMultiDof(column_.data(), 1.0);
  }
  ApplySoftLimits();
}

void JointSpaceTerms::ApplySoftLimits() {
  // the violated rows at the substep's start: sign +1 lower (pos = q - lower), -1 upper
  rows_.clear();
  for (size_t d = 0; d < dofs_.size(); ++d) {
    if (!dofs_[d].limited) continue;
    const double below = q0_[d] - dofs_[d].lower, above = dofs_[d].upper - q0_[d];
    if (below < 0) rows_.push_back({static_cast<int>(d), 1.0, below});
    if (above < 0) rows_.push_back({static_cast<int>(d), -1.0, above});
  }
  if (rows_.empty()) return;
  const int m = static_cast<int>(rows_.size());
  // the columns (M + A)^-1 e_j; the smooth acceleration a0 = (v - v0) / h after K
  auto w = w_.leftCols(m);
  for (int r = 0; r < m; ++r) WeightedColumn(rows_[r].dof, w.col(r));
  const Eigen::Map<const Eigen::VectorXd> v(body_->getVelocityVector() + first_, n_);
  const double dmax = std::clamp(soft_.dmax, kMinImp, kMaxImp);
  const double tc = std::max(soft_.timeconst, 2.0 * h_);  // MuJoCo's refsafe clamp
  const double stiffness = 1.0 / (dmax * dmax * tc * tc * soft_.dampratio * soft_.dampratio);
  const double damping = 2.0 / (dmax * tc);
  auto g = g_.topLeftCorner(m, m);
  auto rhs = rhs_.head(m);
  auto f = f_.head(m);
  f.setZero();
  for (int r = 0; r < m; ++r) {
    const LimitRow& row = rows_[r];
    const int i = dofs_[row.dof].index - first_;
    for (int c = 0; c < m; ++c) g(r, c) = row.sign * rows_[c].sign * w(i, c);
    const double imp = Impedance(row.pos);
    g(r, r) += std::max(kMinVal, g(r, r) * (1.0 - imp) / imp);
    const double vel = row.sign * v0_[i];
    const double a0 = row.sign * (v[i] - v0_[i]) / h_;
    rhs[r] = -damping * vel - stiffness * imp * row.pos - a0;
  }
  // f >= 0 with (A + R) f = a_ref - J a0 where the row pushes (projected Gauss-Seidel).
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double change = 0.0;
    for (int r = 0; r < m; ++r) {
      const double updated = std::max(0.0, f[r] + (rhs[r] - g.row(r).dot(f)) / g(r, r));
      change = std::max(change, std::abs(updated - f[r]));
      f[r] = updated;
    }
    if (change <= 1e-12 * (1.0 + f.cwiseAbs().maxCoeff())) break;
  }
  column_.setZero();
  for (int r = 0; r < m; ++r) column_.segment(first_, n_) += (h_ * rows_[r].sign * f[r]) * w.col(r);
  body_->applyDeltaVeeMultiDof(column_.data(), 1.0);
}

void JointSpaceTerms::CorrectRows(btMultiBodyConstraintArray* rows, btMultiBodyJacobianData* data) {
  if (!has_diagonal_) return;
  // Maps one side's response r to K r in place; returns the change of J r, the side's share of
  // the row's inverse effective mass.
  auto map_side = [&](int jac_index) {
    // with a fixed base, the response's first 6 entries are zero and stay zero
    btScalar* response = &data->m_deltaVelocitiesUnitImpulse[jac_index] + first_;
    const Eigen::Map<const Eigen::VectorXd> r(response, n_);
    const Eigen::Map<const Eigen::VectorXd> j(&data->m_jacobians[jac_index] + first_, n_);
    const double before = j.dot(r);
    dv_.noalias() = k_ * r;
    Eigen::Map<Eigen::VectorXd>(response, n_) = dv_;
    return j.dot(dv_) - before;
  };
  for (int i = 0; i < rows->size(); ++i) {
    btMultiBodySolverConstraint& row = (*rows)[i];
    if (row.m_jacDiagABInv == 0) continue;  // a row Bullet disabled as singular stays disabled
    double change = 0.0;
    if (row.m_multiBodyA == body_) change += map_side(row.m_jacAindex);
    if (row.m_multiBodyB == body_) change += map_side(row.m_jacBindex);
    if (change == 0.0) continue;
    // Every row type keeps m_jacDiagABInv = 1 / d (relaxation 1, checked by the world) and its
    // right-hand sides and mixing proportional to it, so the new d = d + change rescales them.
    const double before = row.m_jacDiagABInv;
    const double after = before / (1.0 + change * before);
    const double ratio = after / before;
    row.m_jacDiagABInv = after;
    row.m_rhs *= ratio;
    row.m_rhsPenetration *= ratio;
    row.m_cfm *= ratio;
  }
}

void JointSpaceDynamicsWorld::solveConstraints(btContactSolverInfo& info) {
  if (terms_ == nullptr) {
    btMultiBodyDynamicsWorld::solveConstraints(info);
    return;
  }
  // why: the rows' effective masses are rescaled assuming relaxation 1 (joint limits always
  // use 1; contacts use m_sor); warm-started rows would carry impulses applied with M^-1.
  SB_CHECK(info.m_sor == 1.0, "joint-space terms: need the solver's SOR at 1, got " << info.m_sor);
  SB_CHECK(!(info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING),
           "joint-space terms: articulated warm starting is not supported");
  // btMultiBodyDynamicsWorld::solveConstraints, with the smooth step corrected in between.
  terms_->BeginSubstep();
  solveExternalForces(info);
  terms_->CorrectSmoothStep();
  buildIslands();
  solveInternalConstraints(info);
}

btScalar JointSpaceConstraintSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
      debug_drawer);
  if (terms_ != nullptr) {
    for (btMultiBodyConstraintArray* rows :
         {&m_multiBodyNonContactConstraints, &m_multiBodyNormalContactConstraints,
          &m_multiBodyFrictionContactConstraints, &m_multiBodyTorsionalFrictionContactConstraints,
          &m_multiBodySpinningFrictionContactConstraints})
      terms_->CorrectRows(rows, &m_data);
  }
  return result;
}

}  // namespace sb::physics
