#include "roost/sim/foul_judge.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "roost/sim/field.hpp"
#include "roost/sim/physics.hpp"

namespace roost::sim {

using protocol::PlayMode;
using protocol::Side;

namespace {

constexpr double kNotStandingZ = 0.25;  // rcssserver3d ProcessAgentState: below this, not standing
constexpr double kGroundZ = 0.15;       // below this, on the ground
constexpr std::size_t kVelocitySamples = 10;
constexpr double kPenaltyHalfWidth = 3.0;  // (PenaltyWidth 3.9 + GoalWidth 2.1) / 2

int cycles(double seconds) {
  return static_cast<int>(seconds / physics::kStep);
}

bool insideOwnPenaltyArea(Side side, const Eigen::Vector3d& p) {
  if (std::abs(p.y()) > kPenaltyHalfWidth) return false;
  const double front = field::kHalfLength - field::kPenaltyDepth;
  return side == Side::kLeft ? (p.x() >= -field::kHalfLength && p.x() <= -front)
                             : (p.x() <= field::kHalfLength && p.x() >= front);
}

// The goalie's area for charging reaches behind the goal line.
bool goalieArea(Side side, const Eigen::Vector3d& p) {
  if (std::abs(p.y()) > kPenaltyHalfWidth) return false;
  const double front = field::kHalfLength - field::kPenaltyDepth;
  return side == Side::kLeft ? p.x() <= -front : p.x() >= front;
}

double angleDeg(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x()) * 180.0 / 3.14159265358979323846;
}

// |a - b| folded into [0, 180].
double angleBetweenDeg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return std::abs(d);
}

// rcssserver3d's SimpleOrder: rank 1 is the smallest; of two equal values the later player ranks higher.
std::vector<int> ranks(const std::vector<double>& values, const std::vector<bool>& skip) {
  std::vector<int> rank(values.size(), 1);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (skip[i]) {
      rank[i] = -1;
      continue;
    }
    for (std::size_t j = i + 1; j < values.size(); ++j) {
      if (skip[j]) continue;
      if (values[i] >= values[j]) {
        ++rank[i];
      } else {
        ++rank[j];
      }
    }
  }
  return rank;
}

}  // namespace

std::string_view foulName(FoulType type) {
  switch (type) {
    case FoulType::kCrowding:
      return "crowding";
    case FoulType::kTouching:
      return "touching";
    case FoulType::kIllegalDefence:
      return "illegal_defence";
    case FoulType::kIncapable:
      return "incapable";
    case FoulType::kCharging:
      return "charging";
  }
  return "unknown";
}

FoulJudge::Counters FoulJudge::fresh() const {
  Counters c;
  c.sinceBallTouch = cycles(rules_.chargingImmunityTime);
  c.chargingTime = cycles(rules_.chargingCollisionMinTime);
  return c;
}

void FoulJudge::reset() {
  for (auto& [id, c] : counters_) {
    auto velocities = std::move(c.velocities);
    const int sinceMoved = c.sinceMoved;
    c = fresh();
    c.velocities = std::move(velocities);
    c.sinceMoved = sinceMoved;
  }
}

void FoulJudge::moved(AgentId id) {
  Counters c = fresh();
  c.sinceMoved = 0;
  counters_[id] = c;
}

void FoulJudge::foul(AgentId id, FoulType type) {
  Counters& c = counters_[id];
  c.fouled = true;
  c.type = type;
}

std::vector<Foul> FoulJudge::judge(const FoulSituation& s) {
  // Players come and go: keep counters only for the ones present.
  std::map<AgentId, Counters> present;
  for (const auto& p : s.players) {
    auto it = counters_.find(p.id);
    present[p.id] = it != counters_.end() ? std::move(it->second) : fresh();
  }
  counters_.swap(present);

  const std::size_t n = s.players.size();
  ballDist_.assign(n, 0);
  std::vector<double> goalDist(n, 0);
  closestToBall_ = {{Side::kLeft, 1000.0}, {Side::kRight, 1000.0}};
  insideArea_ = {{Side::kLeft, 0}, {Side::kRight, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const PlayerSample& p = s.players[i];
    Counters& c = counters_[p.id];
    c.fouled = false;
    ballDist_[i] = (p.position - s.ball).head<2>().norm();
    const double goalX = p.side == Side::kLeft ? -field::kHalfLength : field::kHalfLength;
    goalDist[i] = (p.position.head<2>() - Eigen::Vector2d(goalX, 0)).norm();
    if (p.side != Side::kUnknown) closestToBall_[p.side] = std::min(closestToBall_[p.side], ballDist_[i]);
    c.wasInsideArea = c.insideArea;
    c.insideArea = insideOwnPenaltyArea(p.side, p.position);
    if (c.insideArea) {
      ++insideArea_[p.side];
      if (p.unum == 1) goalDist[i] = 0;  // the goalie is never the one sent out of its own area
    }
    const bool onField = std::abs(p.position.y()) < field::kHalfWidth + 0.1;
    if (p.position.z() < kNotStandingZ && onField) {
      ++c.notStanding;
      c.standing = 0;
    }
    if (p.position.z() < kGroundZ && onField) ++c.ground;
    if (p.position.z() >= kNotStandingZ) {
      ++c.standing;
      c.ground = 0;
    }
    if (c.standing > cycles(0.5)) c.notStanding = 0;
    ++c.sinceBallTouch;
    ++c.chargingTime;
    ++c.sinceMoved;
    if (p.touchingBall) c.sinceBallTouch = 0;
    c.velocities.push_back(p.velocity.head<2>());
    if (c.velocities.size() > kVelocitySamples) c.velocities.pop_front();
  }

  // Ranks within each team (by distance to the ball and to the own goal).
  ballRank_.assign(n, -1);
  goalRank_.assign(n, -1);
  for (const Side side : {Side::kLeft, Side::kRight}) {
    std::vector<std::size_t> team;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.players[i].side == side) team.push_back(i);
    }
    std::sort(team.begin(), team.end(),
              [&](std::size_t x, std::size_t y) { return s.players[x].unum < s.players[y].unum; });
    std::vector<double> db, dg;
    std::vector<bool> skip;
    for (std::size_t i : team) {
      db.push_back(ballDist_[i]);
      dg.push_back(goalDist[i]);
      skip.push_back(false);
    }
    const auto rb = ranks(db, skip), rg = ranks(dg, skip);
    for (std::size_t k = 0; k < team.size(); ++k) {
      ballRank_[team[k]] = rb[k];
      goalRank_[team[k]] = rg[k];
    }
  }

  // Touch groups: the robots connected by contacts this cycle.
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<AgentId, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i)
    index[s.players[i].id] = i;
  for (const auto& t : s.touching) {
    if (!index.count(t.a) || !index.count(t.b)) continue;
    parent[find(index[t.a])] = find(index[t.b]);
  }
  std::map<std::size_t, std::vector<std::size_t>> byRoot;
  for (std::size_t i = 0; i < n; ++i)
    byRoot[find(i)].push_back(i);
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> groupOf(n);
  for (auto& [root, members] : byRoot) {
    for (std::size_t i : members)
      groupOf[i] = groups.size();
    groups.push_back(members);
  }

  chargingFouls(s, groups);
  positionalFouls(s);
  touchGroupFouls(s, groups);

  std::vector<Foul> out;
  for (std::size_t i = 0; i < n; ++i) {
    Counters& c = counters_[s.players[i].id];
    c.groupSize = groups[groupOf[i]].size();
    if (c.fouled) out.push_back({s.players[i].id, s.players[i].side, s.players[i].unum, c.type});
  }
  std::sort(out.begin(), out.end(), [](const Foul& a, const Foul& b) {
    return std::pair(a.side, a.unum) < std::pair(b.side, b.unum);
  });
  return out;
}

void FoulJudge::chargingFouls(const FoulSituation& s, const std::vector<std::vector<std::size_t>>& groups) {
  if (!rules_.useCharging) return;
  const FoulRules& r = rules_;
  for (const auto& g : groups) {
    if (g.size() != 2) continue;
    const PlayerSample* p[2] = {&s.players[g[0]], &s.players[g[1]]};
    Counters* c[2] = {&counters_[p[0]->id], &counters_[p[1]->id]};
    if (p[0]->side == p[1]->side || c[0]->notStanding != 0 || c[1]->notStanding != 0 ||
        c[0]->sinceMoved < cycles(1) || c[1]->sinceMoved < cycles(1) || c[0]->fouled || c[1]->fouled)
      continue;
    Eigen::Vector3d point = (p[0]->position + p[1]->position) / 2;
    for (const auto& t : s.touching) {
      if ((t.a == p[0]->id && t.b == p[1]->id) || (t.a == p[1]->id && t.b == p[0]->id)) point = t.point;
    }
    Eigen::Vector2d v[2], pos[2];
    double speed[2], d[2], aVB[2], aVO[2];
    bool goalie[2];
    for (int i = 0; i < 2; ++i) {
      v[i].setZero();
      for (const auto& sample : c[i]->velocities)
        v[i] += sample;
      if (!c[i]->velocities.empty()) v[i] /= static_cast<double>(c[i]->velocities.size());
      pos[i] = p[i]->position.head<2>();
      speed[i] = v[i].norm();
      d[i] = (pos[i] - s.ball.head<2>()).norm();
      aVB[i] = angleBetweenDeg(angleDeg(v[i]), angleDeg(s.ball.head<2>() - pos[i]));
      goalie[i] = p[i]->unum == 1 && goalieArea(p[i]->side, p[i]->position);
    }
    for (int i = 0; i < 2; ++i)
      aVO[i] = angleBetweenDeg(angleDeg(v[i]), angleDeg(pos[1 - i] - pos[i]));

    bool charging[2] = {true, true};
    if (d[0] < r.chargingMaxBallDist || d[1] < r.chargingMaxBallDist) {
      for (int i = 0; i < 2; ++i)
        charging[i] =
            aVB[i] >= aVO[i] && aVB[i] >= r.chargingMinBallSpeedAngle && speed[i] >= r.chargingMinSpeed;
      if (!charging[0] && !charging[1]) {
        // Both heading for the ball: the one further from it is charging if it aims at the other.
        const double deltaD = std::abs(d[0] - d[1]);
        const double deltaAVO = std::abs(aVO[0] - aVO[1]);
        if (deltaD > r.chargingMinDeltaDist) {
          charging[0] = d[0] > d[1] && (deltaAVO > r.chargingMinDeltaAng || speed[1] < r.chargingMinSpeed);
          charging[1] = d[1] > d[0] && (deltaAVO > r.chargingMinDeltaAng || speed[0] < r.chargingMinSpeed);
        }
      }
    }
    Eigen::Vector2d toCollision[2];
    for (int i = 0; i < 2; ++i) {
      toCollision[i] = (point.head<2>() + pos[1 - i]) / 2 - pos[i];
      if (toCollision[i].norm() > 0) toCollision[i].normalize();
    }
    for (int i = 0; i < 2; ++i) {
      // The opponent moving away from the collision point softens it.
      const double collisionSpeed =
          v[i].dot(toCollision[i]) + 0.5 * std::min(0.0, v[1 - i].dot(toCollision[1 - i]));
      charging[i] =
          charging[i] && speed[i] >= r.chargingMinSpeed && collisionSpeed >= r.chargingMinCollisionSpeed;
    }
    for (int i = 0; i < 2; ++i) {
      if (!charging[i]) continue;
      if (goalie[i]) {
        c[1 - i]->sinceBallTouch = 0;
      } else if (c[i]->sinceBallTouch < cycles(r.chargingImmunityTime)) {
        c[1 - i]->sinceBallTouch = std::min(c[1 - i]->sinceBallTouch, c[i]->sinceBallTouch);
      }
      c[1 - i]->chargingTime = std::min(c[1 - i]->chargingTime, c[i]->chargingTime);
    }
    if (charging[0] && charging[1]) charging[0] = charging[1] = false;
    for (int i = 0; i < 2; ++i) {
      if (charging[i] && !goalie[i] && c[i]->chargingTime >= cycles(r.chargingCollisionMinTime) &&
          c[i]->sinceBallTouch >= cycles(r.chargingImmunityTime))
        foul(p[i]->id, FoulType::kCharging);
    }
    if (!charging[0] && !charging[1]) c[0]->chargingTime = c[1]->chargingTime = 0;
  }
}

void FoulJudge::positionalFouls(const FoulSituation& s) {
  const FoulRules& r = rules_;
  for (std::size_t i = 0; i < s.players.size(); ++i) {
    const PlayerSample& p = s.players[i];
    if (p.side == Side::kUnknown) continue;
    Counters& c = counters_[p.id];
    if (c.fouled) continue;
    const Side opp = p.side == Side::kLeft ? Side::kRight : Side::kLeft;
    const bool ownKickOff = (s.mode == PlayMode::kKickOffLeft && p.side == Side::kLeft) ||
                            (s.mode == PlayMode::kKickOffRight && p.side == Side::kRight);
    const bool crowdingNear = !ownKickOff && p.unum != 1 && closestToBall_[opp] < r.minOppDistance;
    const bool goalieEntered = [&] {
      for (std::size_t k = 0; k < s.players.size(); ++k) {
        const PlayerSample& q = s.players[k];
        if (q.side != p.side || q.unum != 1) continue;
        const Counters& g = counters_[q.id];
        return !g.wasInsideArea && g.insideArea;
      }
      return false;
    }();
    const bool goalie = p.unum == 1;
    if (crowdingNear && ballDist_[i] <= r.min3PlDistance + 0.01 && ballRank_[i] == 3) {
      foul(p.id, FoulType::kCrowding);
    } else if (crowdingNear && ballDist_[i] <= r.min2PlDistance + 0.01 && ballRank_[i] == 2) {
      foul(p.id, FoulType::kCrowding);
    } else if (insideArea_[p.side] > r.maxPlayersInsideOwnArea && !goalie && c.insideArea &&
               (!c.wasInsideArea || (goalieEntered && goalRank_[i] == r.maxPlayersInsideOwnArea + 1))) {
      foul(p.id, FoulType::kIllegalDefence);
    } else if (c.ground > cycles(goalie ? r.goalieGroundMaxTime : r.groundMaxTime) ||
               c.notStanding > cycles(goalie ? r.goalieNotStandingMaxTime : r.notStandingMaxTime)) {
      foul(p.id, FoulType::kIncapable);
    }
  }
}

void FoulJudge::touchGroupFouls(const FoulSituation& s, std::vector<std::vector<std::size_t>>& groups) {
  const int maxSize = rules_.maxTouchGroupSize;
  for (auto& g : groups) {
    // rcssserver3d shuffles the players; here they are taken by side, then uniform number.
    std::vector<std::size_t> order = g;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return std::pair(s.players[x].side, s.players[x].unum) <
             std::pair(s.players[y].side, s.players[y].unum);
    });
    std::vector<std::size_t> members = g;
    const auto erase = [&](std::size_t k) {
      members.erase(std::remove(members.begin(), members.end(), k), members.end());
    };
    for (std::size_t i : order) {
      const PlayerSample& me = s.players[i];
      Counters& mine = counters_[me.id];
      if (std::find(members.begin(), members.end(), i) == members.end()) continue;
      if (mine.fouled) {
        erase(i);
        continue;
      }
      if (mine.groupSize != 1 || static_cast<int>(members.size()) <= maxSize) continue;
      int mates = 0, fouled = 0;
      std::optional<std::size_t> lastOpp, lastMate;
      for (std::size_t k : members) {
        const PlayerSample& q = s.players[k];
        if (counters_[q.id].fouled) {
          ++fouled;
          continue;
        }
        if (q.side == me.side) ++mates;
        if (q.unum != 1 || maxSize < 2) (q.side == me.side ? lastMate : lastOpp) = k;
      }
      if (static_cast<int>(members.size()) <= maxSize - fouled) continue;
      std::optional<std::size_t> culprit;
      if (mates >= static_cast<int>(members.size()) - mates) {
        culprit = (me.unum == 1 && maxSize > 1) ? lastMate : std::optional<std::size_t>(i);
      } else {
        culprit = lastOpp;  // I joined last, but the opponents are more
      }
      if (!culprit) continue;
      foul(s.players[*culprit].id, FoulType::kTouching);
      erase(*culprit);
    }
    g = members;
  }
}

}  // namespace roost::sim
