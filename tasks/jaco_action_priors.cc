#include "tasks/jaco_action_priors.h"

#include <memory>

#include "physics/urdf_loader.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_stateless_catch.h"
#include "tasks/jaco_stateless_hit.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_stateless_toss.h"
#include "tasks/jaco_world.h"

namespace sb::tasks {

namespace {

// An observation-only controller on its own robot model and kinematics, so a policy that holds
// it needs nothing else.
template <class Controller>
class OwnKinematicsPrior final : public env::ActionPrior {
 public:
  OwnKinematicsPrior()
      : model_(physics::LoadUrdfFile(JacoUrdfPath())), kin_(model_), controller_(kin_) {}
  OwnKinematicsPrior(const OwnKinematicsPrior&) = delete;  // kin_, controller_ point into *this
  OwnKinematicsPrior& operator=(const OwnKinematicsPrior&) = delete;

  void Act(const Eigen::Ref<const Eigen::VectorXd>& obs,
           Eigen::Ref<Eigen::VectorXd> action) const override {
    action = controller_.Act(obs);
  }

 private:
  physics::RobotModel model_;
  JacoKinematics kin_;
  Controller controller_;
};

template <class Controller>
env::NamedActionPrior Prior(const char* name) {
  return {name, [] { return std::make_shared<const OwnKinematicsPrior<Controller>>(); }};
}

}  // namespace

std::vector<env::NamedActionPrior> JacoPickActionPriors() {
  return {Prior<StatelessPick>("stateless-pick")};
}

std::vector<env::NamedActionPrior> JacoTossActionPriors() {
  return {Prior<StatelessToss>("stateless-toss")};
}

std::vector<env::NamedActionPrior> JacoHitActionPriors() {
  return {Prior<StatelessHit>("stateless-hit")};
}

std::vector<env::NamedActionPrior> JacoCatchActionPriors() {
  return {Prior<StatelessCatch>("stateless-catch")};
}

}  // namespace sb::tasks
