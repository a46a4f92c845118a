#include <stdexcept>
#include <string>

#include "ode_runtime.hpp"
#include "roost/sim/field.hpp"
#include "simulation_impl.hpp"

namespace roost::sim {

namespace {

constexpr int kSpawnColumns = 15;

}  // namespace

// Torso orientation of a robot facing yawDeg in the field (0 = +x). The robot's forward is its local +y.
Eigen::Isometry3d uprightPose(const Eigen::Vector3d& position, double yawDeg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(robot::degToRad(yawDeg - 90), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

// Spawn points off the pitch behind the -y touch line, 2 m apart, so that robots never pile up.
Eigen::Vector3d spawnPoint(AgentId slot) {
  const auto s = static_cast<int>(slot % (kSpawnColumns * 4));
  return {-14.0 + 2.0 * (s % kSpawnColumns), -11.5 - 1.5 * (s / kSpawnColumns), kBeamHeight};
}

// The left team in the first row, the right team in the second (uniform numbers above 15 further out).
std::uint32_t playerSlot(protocol::Side side, int unum) {
  const auto u = static_cast<std::uint32_t>(unum - 1);
  const std::uint32_t row = (side == protocol::Side::kRight ? 1 : 0) + 2 * (u / kSpawnColumns);
  return row * kSpawnColumns + u % kSpawnColumns;
}

// Far from the streams of addAgent's ids (0, 1, ...).
std::uint64_t playerStream(protocol::Side side, int unum) {
  return (side == protocol::Side::kRight ? 2ull : 1ull) << 32 | static_cast<std::uint32_t>(unum);
}

Simulation::Impl::Impl(const SimConfig& c) : config(c) {
  ensureOde();
  world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, physics::kGravity);
  dWorldSetCFM(world, physics::kWorldCfm);
  dWorldSetERP(world, physics::kWorldErp);
  dWorldSetContactSurfaceLayer(world, physics::kContactSurfaceLayer);
  space = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(space, 0);  // geoms and sub-spaces are destroyed by their owners

  ground = dCreatePlane(space, 0, 0, 1, 0);
  groundTag.kind = GeomKind::kGround;
  dGeomSetData(ground, &groundTag);

  ball = dBodyCreate(world);
  dMass m;
  dMassSetSphereTotal(&m, physics::kBallMass, physics::kBallRadius);
  dBodySetMass(ball, &m);
  dBodySetPosition(ball, 0, 0, physics::kBallRadius);
  ballGeom = dCreateSphere(space, physics::kBallRadius);
  dGeomSetBody(ballGeom, ball);
  ballTag.kind = GeomKind::kBall;
  dGeomSetData(ballGeom, &ballTag);

  addGoal(-1);
  addGoal(1);
  contacts = std::make_unique<ContactStep>(world, space);

  stepper = std::make_unique<IslandStepper>(world, config.threads, config.adaptiveThreads);
}

Simulation::Impl::~Impl() {
  batches.reset();
  stepper.reset();
  agents.clear();
  contacts.reset();
  for (dGeomID g : goalGeoms)
    dGeomDestroy(g);
  dGeomDestroy(ballGeom);
  dGeomDestroy(ground);
  dBodyDestroy(ball);
  dSpaceDestroy(space);
  dWorldDestroy(world);
}

void Simulation::Impl::stepPhysics() {
  collide();
  stepper->step(physics::kStep);
  contacts->finish();
}

void Simulation::Impl::collide() {
  // The robots' spaces and the ball back in one order (newest robot first, the ball last, so the ball
  // heads the list as after a one-thread step of robots apart): the pairs, contacts and their sums do not
  // depend on which island thread moved what first.
  std::vector<dGeomID> order;
  order.reserve(agents.size() + 1);
  for (auto it = agents.rbegin(); it != agents.rend(); ++it)
    order.push_back(reinterpret_cast<dGeomID>((*it)->body->space()));
  order.push_back(ballGeom);
  restoreOrder(space, order);
  contacts->collide();
}

// Posts and crossbar of the goal on side sign (-1 left, +1 right), static boxes the ball bounces off.
void Simulation::Impl::addGoal(double sign) {
  const double t = field::kGoalPostThickness;
  const double x = sign * (field::kHalfLength + t / 2);
  for (double y : {-field::kGoalWidth / 2 - t / 2, field::kGoalWidth / 2 + t / 2}) {
    dGeomID post = dCreateBox(space, t, t, field::kGoalHeight + t);
    dGeomSetPosition(post, x, y, (field::kGoalHeight + t) / 2);
    goalGeoms.push_back(post);
  }
  dGeomID bar = dCreateBox(space, t, field::kGoalWidth + 2 * t, t);
  dGeomSetPosition(bar, x, 0, field::kGoalHeight + t / 2);
  goalGeoms.push_back(bar);
  goalTag.kind = GeomKind::kGoal;
  for (dGeomID g : goalGeoms)
    dGeomSetData(g, &goalTag);
}

AgentState& Simulation::Impl::agent(AgentId id) {
  for (auto& a : agents) {
    if (a->id == id) return *a;
  }
  throw std::out_of_range("simulation: no agent with id " + std::to_string(id));
}

}  // namespace roost::sim
