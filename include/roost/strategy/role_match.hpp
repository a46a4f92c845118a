#pragma once
// Who plays which role: the goalie is fixed by uniform number; the other robots are matched to the roles of
// the item group by group in priority order, each group optimally (Hungarian method) on the squared
// distance between each robot and each role's target. With fewer robots than roles the last roles of the
// item (in serving order) are dropped. Robots are taken in uniform-number order and ties are broken by that
// order, so the same situation always gives the same assignment.
//
// Hysteresis (rematch): each robot's cost for the role it already holds is lowered, so two robots about
// equally far from two targets do not swap roles every cycle. It depends only on the previous assignment,
// which every agent of the team computed alike, so they stay in agreement.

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

// How much a robot's current role is preferred: its cost for that role is
// max(0, squared distance * keepRatio - keepBonus). keepRatio 1 and keepBonus 0: no preference.
struct RoleHysteresis {
  double keepRatio = 0.75;
  double keepBonus = 1.0;  // m²
  // s; at each multiple of this server time Match Always matches without the preference, so agents whose
  // previous assignments differ (one missed a message) agree again. 0: never.
  double resyncPeriod = 5;

  static RoleHysteresis none() { return {1, 0, 0}; }
};

class RoleMatcher {
 public:
  // Matches every role afresh (Match Always, and Match Once on entering a state).
  RoleAssignment match(const RoleMatchItem& item, const Situation& situation, int goalieUnum);
  // Matches every role afresh like match(), but with each robot's cost for the role it holds in `previous`
  // (by name) lowered by `hysteresis`.
  RoleAssignment rematch(const RoleAssignment& previous, const RoleHysteresis& hysteresis,
                         const RoleMatchItem& item, const Situation& situation, int goalieUnum);
  // Keeps each robot's previous role while the role still exists (by name) among the roles kept for the
  // robots present; only robots without one are matched, to the roles left (No Match, and a Match Once
  // state after a robot came or went). Targets and tasks are always the item's current ones.
  RoleAssignment keep(const RoleAssignment& previous, const RoleMatchItem& item, const Situation& situation,
                      int goalieUnum);

 private:
  enum class Previous { kIgnore, kKeep, kPrefer };
  RoleAssignment assign(const RoleAssignment* previous, Previous use, const RoleHysteresis& hysteresis,
                        const RoleMatchItem& item, const Situation& situation, int goalieUnum);

  HungarianSolver solver_;
  CostMatrix costs_;
};

}  // namespace roost::strategy
