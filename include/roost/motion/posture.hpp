#pragma once
// Built-in named postures (joint targets in radians), usable before any file in conf/ is loaded.

#include <optional>
#include <string_view>
#include <vector>

#include "roost/robot/joints.hpp"

namespace roost::motion {

// Upright stand: knees bent 50 deg (hip and ankle pitch 25 deg each, so the torso and feet stay level and
// the centre of mass sits over the feet), arms down 10 deg forward of vertical and 15 deg out, clear of
// the thighs.
const robot::JointArray& standPosture();

// The lower posture the gaits start from and return to: knees bent 70 deg, so a stepping leg has room
// to lift its foot.
const robot::JointArray& walkReadyPosture();

// Every joint at 0 (legs straight, arms pointing forward): the model's reference pose.
const robot::JointArray& zeroPosture();

// "stand", "walk_ready", "zero"; nullopt otherwise.
std::optional<robot::JointArray> postureByName(std::string_view name);
std::vector<std::string_view> postureNames();

}  // namespace roost::motion
