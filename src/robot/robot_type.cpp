#include "roost/robot/robot_type.hpp"

#include <stdexcept>
#include <string>

namespace roost::robot {

const RobotTypeParams& robotType(int type) {
  if (!isValidRobotType(type)) {
    throw std::invalid_argument("robot type " + std::to_string(type) + " is not one of 0-4");
  }
  return kRobotTypes[static_cast<std::size_t>(type)];
}

}  // namespace roost::robot
