// The overlapped step (Simulation::prepareStep, readyToStep; step() ends it): docs/sim.md.

#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "ode_runtime.hpp"
#include "roost/sim/simulation.hpp"
#include "simulation_impl.hpp"

namespace roost::sim {

namespace {

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

void Simulation::Impl::applyMotors(AgentState& a) {
  robot::JointArray velocity = a.targetVelocity;
  for (std::size_t j = 0; j < velocity.size(); ++j) {
    if (a.frozenUntil[j] > cycle) velocity[j] = 0;
  }
  a.body->applyMotors(velocity);
}

void Simulation::Impl::updateBodyMap() {
  const std::size_t n = agents.size();
  bool same = bodyMapAgents.size() == n;
  for (std::size_t i = 0; same && i < n; ++i)
    same = bodyMapAgents[i] == agents[i]->id;
  if (same && !bodiesOfOwner.empty()) return;
  bodyMapAgents.clear();
  bodyOwner.clear();
  bodiesOfOwner.assign(n + 1, {});
  for (std::size_t i = 0; i < n; ++i) {
    bodyMapAgents.push_back(agents[i]->id);
    const NaoBody& body = *agents[i]->body;
    for (const robot::BodyPart* part : body.allParts()) {
      bodyOwner[body.body(part->id)] = i;
      bodiesOfOwner[i].push_back(body.body(part->id));
    }
  }
  bodyOwner[ball] = n;  // the ball's owner is n
  bodiesOfOwner[n].push_back(ball);
}

void Simulation::Impl::requireNotPrepared(const char* call) const {
  if (prepared) throw std::logic_error(std::string("simulation: ") + call + " between prepareStep and step");
}

void Simulation::prepareStep() {
  Impl& s = *impl_;
  if (s.prepared) return;
  ensureOde();
  // What step() does before its collision pass, but the motors (readyToStep): nothing of it reads the
  // motors, and the drag forces wait in the bodies' accumulators until their island is stepped.
  for (auto& a : s.agents) {
    a->body->applyDrag();
    a->previousTorsoVelocity = a->body->linearVelocity(robot::BodyPartId::kTorso);
    a->readyToStep = false;  // the foot loads stay for perceive until step()
    a->headBeforeStep = a->body->pose(robot::BodyPartId::kHead).translation();
  }
  s.applyBallDrag();
  s.collide();
  s.gatherVisible();  // what the cameras see now, for the perceptions sent while islands are stepped

  // ODE's islands: each robot is one through its hinges; contacts join robots and the ball.
  const std::size_t n = s.agents.size();
  s.updateBodyMap();
  const auto& owner = s.bodyOwner;
  const auto& bodiesOf = s.bodiesOfOwner;
  std::vector<std::size_t> parent(n + 1);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const auto& [a, b] : s.contacts->bodyLinks()) {
    const auto ia = owner.find(a), ib = owner.find(b);
    if (ia == owner.end() || ib == owner.end())
      throw std::logic_error("simulation: a contact with a body of no robot");
    parent[findRoot(parent, ia->second)] = findRoot(parent, ib->second);
  }
  std::vector<std::size_t> islandOfRoot(n + 1, n + 1);
  std::vector<std::vector<dBodyID>> islands;
  s.islandOf.assign(n, 0);
  s.unready.clear();
  for (std::size_t i = 0; i <= n; ++i) {
    const std::size_t root = findRoot(parent, i);
    if (islandOfRoot[root] > n) {
      islandOfRoot[root] = islands.size();
      islands.emplace_back();
      s.unready.push_back(0);
    }
    const std::size_t island = islandOfRoot[root];
    islands[island].insert(islands[island].end(), bodiesOf[i].begin(), bodiesOf[i].end());
    if (i < n) {
      s.islandOf[i] = island;
      ++s.unready[island];
    }
  }
  if (!s.batches) s.batches = std::make_unique<IslandBatches>(*s.stepper, physics::kStep);
  s.batches->begin(std::move(islands));
  s.prepared = true;
  s.ballAloneReleased = false;  // with the first robot: the perceptions before it still see the ball
}

void Simulation::readyToStep(AgentId id) {
  Impl& s = *impl_;
  if (!s.prepared) return;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    AgentState& a = *s.agents[i];
    if (a.id != id) continue;
    if (a.readyToStep) return;
    s.applyMotors(a);
    a.readyToStep = true;
    if (--s.unready[s.islandOf[i]] == 0) s.batches->release(s.islandOf[i]);
    if (!s.ballAloneReleased) {
      s.ballAloneReleased = true;
      for (std::size_t k = 0; k < s.unready.size(); ++k)
        if (s.unready[k] == 0) s.batches->release(k);  // an island without robots (the ball alone)
    }
    return;
  }
  throw std::out_of_range("simulation: no agent with id " + std::to_string(id));
}

bool Simulation::stepPrepared() const {
  return impl_->prepared;
}

int Simulation::lastStepBatches() const {
  return impl_->batches ? impl_->batches->lastBatches() : 0;
}

}  // namespace roost::sim
