#pragma once
// What the agent hands motion each cycle, from the in-process simulator's perception (the in-process
// integration tests drive MotionSystem the way roost-agent does, without the socket).
#include "roost/motion/motion_system.hpp"
#include "roost/protocol/perception.hpp"
#include "roost/robot/joints.hpp"

namespace roost::test {

inline motion::MotionInput motionInputFrom(const protocol::Perception& p, int cycle) {
  motion::MotionInput in;
  in.time = p.time.value_or(cycle * 0.02);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    in.angles[i] = robot::degToRad(p.jointAnglesDeg[i].value_or(0));
  if (p.gyroDegPerSec) in.gyroDegPerSec = *p.gyroDegPerSec;
  if (p.acceleration) in.acc = *p.acceleration;
  return in;
}

}  // namespace roost::test
