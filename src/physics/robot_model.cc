#include "physics/robot_model.h"

#include "common/enum_names.h"

namespace sb::physics {

namespace {

constexpr EnumName<JointType> kJointTypeNames[] = {{JointType::kFixed, "fixed"},
                                                   {JointType::kRevolute, "revolute"},
                                                   {JointType::kContinuous, "continuous"},
                                                   {JointType::kPrismatic, "prismatic"}};

}  // namespace

const char* JointTypeName(JointType type) { return NameOf(kJointTypeNames, type, "unknown"); }

int RobotModel::LinkIndex(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::JointIndex(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

double RobotModel::TotalMass() const {
  double total = 0.0;
  for (const auto& link : links) total += link.mass;
  return total;
}

}  // namespace sb::physics
