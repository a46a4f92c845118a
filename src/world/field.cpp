#include "roost/world/field.hpp"

#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

using protocol::Landmark;

Field::Field(protocol::Side side, FieldDimensions dims) : side_(side), dims_(dims) {
  const double hl = halfLength(), hw = halfWidth(), gy = dims_.goalWidth / 2, gz = dims_.goalHeight;
  // Global positions (PROTOCOL.md), in the order of protocol::Landmark.
  const std::array<Eigen::Vector3d, 8> global{{{-hl, hw, 0},
                                               {-hl, -hw, 0},
                                               {hl, hw, 0},
                                               {hl, -hw, 0},
                                               {-hl, gy, gz},
                                               {-hl, -gy, gz},
                                               {hl, gy, gz},
                                               {hl, -gy, gz}}};
  for (std::size_t i = 0; i < global.size(); ++i) {
    const Eigen::Vector2d own = fromGlobal(global[i].head<2>());
    landmarks_[i] = {own.x(), own.y(), global[i].z()};
  }

  const double px = hl - dims_.penaltyDepth, py = dims_.penaltyWidth / 2;
  const std::vector<FieldLine> global_lines{
      {{-hl, hw}, {hl, hw}}, {{-hl, -hw}, {hl, -hw}}, {{-hl, -hw}, {-hl, hw}}, {{hl, -hw}, {hl, hw}},
      {{0, -hw}, {0, hw}},   {{-px, -py}, {-px, py}}, {{-hl, py}, {-px, py}},  {{-hl, -py}, {-px, -py}},
      {{px, -py}, {px, py}}, {{px, py}, {hl, py}},    {{px, -py}, {hl, -py}},
  };
  for (const auto& l : global_lines)
    lines_.push_back({fromGlobal(l.a), fromGlobal(l.b)});

  const int n = dims_.centreCircleSegments;
  const double r = dims_.centreCircleRadius;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    circle_.push_back({{r * std::cos(a0), r * std::sin(a0)}, {r * std::cos(a1), r * std::sin(a1)}});
  }
}

bool Field::isGoalPost(Landmark id) const {
  return id == Landmark::kG1L || id == Landmark::kG2L || id == Landmark::kG1R || id == Landmark::kG2R;
}

bool Field::isOwnGoalPost(Landmark id) const {
  return isGoalPost(id) && landmark(id).x() < 0;
}

bool Field::contains(const Eigen::Vector2d& p, double margin) const {
  return std::abs(p.x()) <= halfLength() + margin && std::abs(p.y()) <= halfWidth() + margin;
}

double Field::headingToGlobal(double ownHeading) const {
  return mirrored() ? normalizeAngle(ownHeading + kPi) : normalizeAngle(ownHeading);
}

}  // namespace roost::world
