#include "roost/strategy/role_match.hpp"

#include <algorithm>
#include <cmath>

namespace roost::strategy {

std::string_view matchModeName(MatchMode m) {
  switch (m) {
    case MatchMode::kNoMatch:
      return "none";
    case MatchMode::kMatchOnce:
      return "once";
    case MatchMode::kMatchAlways:
      return "always";
  }
  return "always";
}

Eigen::Vector2d resolveTarget(const Target& t, const Situation& s) {
  const Eigen::Vector2d ball = s.ball ? s.ball->position : Eigen::Vector2d::Zero();
  Eigen::Vector2d p = t.offset;
  if (t.relative == Target::Relative::kBall) p += ball;
  if (t.relative == Target::Relative::kBallX) p.x() += ball.x();
  p.x() = std::clamp(p.x(), t.minX, t.maxX);
  p.y() = std::clamp(p.y(), t.minY, t.maxY);
  return p;
}

std::vector<const RoleSpec*> RoleMatchItem::orderedRoles() const {
  std::vector<const RoleSpec*> out;
  for (const auto& g : groups) {
    for (const auto& r : g.roles)
      out.push_back(&r);
  }
  return out;
}

const PlayState* Play::state(std::string_view name) const {
  for (const auto& s : states) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const RoleEntry* RoleAssignment::of(int unum) const {
  for (const auto& e : entries) {
    if (e.unum == unum) return &e;
  }
  return nullptr;
}

const RoleEntry* RoleAssignment::byRole(std::string_view role) const {
  for (const auto& e : entries) {
    if (e.role == role) return &e;
  }
  return nullptr;
}

RoleAssignment RoleMatcher::match(const RoleMatchItem& item, const Situation& situation, int goalieUnum) {
  return assign(nullptr, Previous::kIgnore, RoleHysteresis::none(), item, situation, goalieUnum);
}

RoleAssignment RoleMatcher::rematch(const RoleAssignment& previous, const RoleHysteresis& hysteresis,
                                    const RoleMatchItem& item, const Situation& situation, int goalieUnum) {
  return assign(&previous, Previous::kPrefer, hysteresis, item, situation, goalieUnum);
}

RoleAssignment RoleMatcher::keep(const RoleAssignment& previous, const RoleMatchItem& item,
                                 const Situation& situation, int goalieUnum) {
  return assign(&previous, Previous::kKeep, RoleHysteresis::none(), item, situation, goalieUnum);
}

RoleAssignment RoleMatcher::assign(const RoleAssignment* previous, Previous use,
                                   const RoleHysteresis& hysteresis, const RoleMatchItem& item,
                                   const Situation& situation, int goalieUnum) {
  RoleAssignment out;
  std::vector<const TeamRobot*> robots;
  for (const auto& r : situation.teammates) {
    if (r.unum != goalieUnum) robots.push_back(&r);
  }
  std::sort(robots.begin(), robots.end(),
            [](const TeamRobot* a, const TeamRobot* b) { return a->unum < b->unum; });
  robots.erase(std::unique(robots.begin(), robots.end(),
                           [](const TeamRobot* a, const TeamRobot* b) { return a->unum == b->unum; }),
               robots.end());
  for (const auto& r : situation.teammates) {
    if (r.unum == goalieUnum && goalieUnum > 0) {
      out.entries.push_back(
          {r.unum, item.goalie.name, item.goalie.task, resolveTarget(item.goalie.target, situation)});
      break;
    }
  }
  // The missing-robot rule: only the first roles, as many as there are field robots.
  std::vector<const RoleSpec*> roles = item.orderedRoles();
  if (roles.size() > robots.size()) roles.resize(robots.size());

  std::vector<char> robotTaken(robots.size(), 0), roleTaken(roles.size(), 0);
  std::vector<RoleEntry> field;
  auto give = [&](std::size_t robot, std::size_t role) {
    robotTaken[robot] = roleTaken[role] = 1;
    field.push_back({robots[robot]->unum, roles[role]->name, roles[role]->task,
                     resolveTarget(roles[role]->target, situation)});
  };
  if (use == Previous::kKeep) {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RoleEntry* had = previous->of(robots[i]->unum);
      if (had == nullptr) continue;
      for (std::size_t j = 0; j < roles.size(); ++j) {
        if (!roleTaken[j] && roles[j]->name == had->role) {
          give(i, j);
          break;
        }
      }
    }
  }
  // Group by group (roles are in serving order, so a group is a run of consecutive roles).
  std::size_t begin = 0;
  for (const auto& group : item.groups) {
    const std::size_t end = std::min(roles.size(), begin + group.roles.size());
    std::vector<std::size_t> freeRoles, freeRobots;
    for (std::size_t j = begin; j < end; ++j) {
      if (!roleTaken[j]) freeRoles.push_back(j);
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (!robotTaken[i]) freeRobots.push_back(i);
    }
    begin = end;
    if (freeRoles.empty() || freeRobots.empty()) continue;
    costs_.rows = freeRobots.size();
    costs_.cols = freeRoles.size();
    costs_.cost.resize(costs_.rows * costs_.cols);
    for (std::size_t r = 0; r < freeRobots.size(); ++r) {
      for (std::size_t c = 0; c < freeRoles.size(); ++c) {
        const Eigen::Vector2d target = resolveTarget(roles[freeRoles[c]]->target, situation);
        const Eigen::Vector2d d = robots[freeRobots[r]]->position - target;
        double cost = d.squaredNorm();
        if (!std::isfinite(cost)) {
          cost = 1e12;  // a robot at an unknown place comes last
        } else if (use == Previous::kPrefer) {
          const RoleEntry* had = previous->of(robots[freeRobots[r]]->unum);
          if (had != nullptr && had->role == roles[freeRoles[c]]->name)
            cost = std::max(0.0, cost * hysteresis.keepRatio - hysteresis.keepBonus);
        }
        costs_(r, c) = cost;
      }
    }
    const Assignment& a = solver_.solve(costs_);
    for (std::size_t r = 0; r < freeRobots.size(); ++r) {
      if (a.columnOfRow[r] >= 0) give(freeRobots[r], freeRoles[static_cast<std::size_t>(a.columnOfRow[r])]);
    }
  }
  out.entries.insert(out.entries.end(), field.begin(), field.end());
  std::sort(out.entries.begin(), out.entries.end(),
            [](const RoleEntry& a, const RoleEntry& b) { return a.unum < b.unum; });
  return out;
}

}  // namespace roost::strategy
