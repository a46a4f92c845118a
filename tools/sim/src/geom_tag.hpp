#pragma once
// What an ODE geom belongs to, stored as the geom's data pointer; the contact callback reads it.

#include <cstdint>

#include "roost/robot/body.hpp"

namespace roost::sim {

class NaoBody;

enum class GeomKind : std::uint8_t { kGround, kBall, kRobot, kGoal };

struct GeomTag {
  GeomKind kind = GeomKind::kGround;
  NaoBody* robot = nullptr;  // for kRobot
  robot::BodyPartId part = robot::BodyPartId::kTorso;
};

}  // namespace roost::sim
