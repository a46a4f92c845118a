#pragma once
// Who plays which role: the goalie is fixed by uniform number; the other robots are matched to the roles of
// the item group by group in priority order, each group optimally (Hungarian method) on the squared
// distance between each robot and each role's target. With fewer robots than roles the last roles of the
// item (in serving order) are dropped. Robots are taken in uniform-number order and ties are broken by that
// order, so the same situation always gives the same assignment.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "roost/strategy/hungarian.hpp"
#include "roost/strategy/play.hpp"
#include "roost/strategy/situation.hpp"

namespace roost::strategy {

struct RoleEntry {
  int unum = 0;
  std::string role;
  std::string task;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
};

struct RoleAssignment {
  std::vector<RoleEntry> entries;  // sorted by uniform number; robots without a role have no entry

  const RoleEntry* of(int unum) const;
  const RoleEntry* byRole(std::string_view role) const;
};

class RoleMatcher {
 public:
  // Matches every role afresh (Match Always, and Match Once on entering a state).
  RoleAssignment match(const RoleMatchItem& item, const Situation& situation, int goalieUnum);
  // Keeps each robot's previous role while the role still exists (by name) among the roles kept for the
  // robots present; only robots without one are matched, to the roles left (No Match, and a Match Once
  // state after a robot came or went). Targets and tasks are always the item's current ones.
  RoleAssignment keep(const RoleAssignment& previous, const RoleMatchItem& item, const Situation& situation,
                      int goalieUnum);

 private:
  RoleAssignment assign(const RoleAssignment* previous, const RoleMatchItem& item, const Situation& situation,
                        int goalieUnum);

  HungarianSolver solver_;
  CostMatrix costs_;
};

}  // namespace roost::strategy
