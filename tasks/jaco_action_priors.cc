#include "tasks/jaco_action_priors.h"

#include <memory>

#include "physics/urdf_loader.h"
#include "tasks/jaco_kinematics.h"
#include "tasks/jaco_stateless_pick.h"
#include "tasks/jaco_world.h"

namespace sb::tasks {

namespace {

// Owns its robot model and kinematics, so a policy that holds it needs nothing else.
class StatelessPickPrior final : public env::ActionPrior {
 public:
  StatelessPickPrior() : model_(physics::LoadUrdfFile(JacoUrdfPath())), kin_(model_), pick_(kin_) {}
  StatelessPickPrior(const StatelessPickPrior&) = delete;  // kin_ and pick_ point into *this
  StatelessPickPrior& operator=(const StatelessPickPrior&) = delete;

  void Act(const Eigen::Ref<const Eigen::VectorXd>& obs,
           Eigen::Ref<Eigen::VectorXd> action) const override {
    action = pick_.Act(obs);
  }

 private:
  physics::RobotModel model_;
  JacoKinematics kin_;
  StatelessPick pick_;
};

}  // namespace

std::vector<env::NamedActionPrior> JacoPickActionPriors() {
  return {{"stateless-pick", [] { return std::make_shared<const StatelessPickPrior>(); }}};
}

}  // namespace sb::tasks
