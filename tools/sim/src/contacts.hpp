#pragma once
// Collision detection and contact joints for one step: at most 4 contacts per geom pair, surface
// parameters mixed from the two surfaces, robot inner collisions off, and contact forces on the feet
// recorded for the FRP perceptors.

#include <array>
#include <deque>
#include <utility>
#include <vector>

#include <ode/ode.h>

#include "geom_tag.hpp"

namespace roost::sim {

// rcssserver3d's surface of one geom, as its ContactJointHandler holds it.
struct Surface {
  int mode = 0;  // dContactSoftERP | dContactSoftCFM | dContactBounce | dContactSlip1 | dContactSlip2
  double mu = dInfinity;
  double softErp = 0, softCfm = 0, bounce = 0, bounceVel = 0, slip = 0;
};

Surface surfaceOf(GeomKind kind);

// The parameters of a contact between two surfaces: mu averaged; every other value taken from the
// surface that sets it, or averaged when both do (ContactJointHandler::CalcSurfaceParam).
dSurfaceParameters mixSurfaces(const Surface& a, const Surface& b);

class ContactStep {
 public:
  ContactStep(dWorldID world, dSpaceID space);
  ~ContactStep();
  ContactStep(const ContactStep&) = delete;
  ContactStep& operator=(const ContactStep&) = delete;

  // Creates this step's contact joints.
  void collide();
  // The robot whose part touched the ball in this step's contacts (the last one found), if any.
  NaoBody* ballToucher() const { return ballToucher_; }
  // Pairs of different robots whose parts touch in this step's contacts, each pair once, with the first
  // contact point found (the referee's touch groups and charging).
  struct RobotTouch {
    NaoBody* a = nullptr;
    NaoBody* b = nullptr;
    std::array<double, 3> point{};
  };
  const std::vector<RobotTouch>& robotTouches() const { return robotTouches_; }
  // The pairs of bodies this step's contact joints join (both bodies dynamic), once per geom pair: with
  // the robots' own joints, what ODE's island search connects (IslandBatches).
  const std::vector<std::pair<dBodyID, dBodyID>>& bodyLinks() const { return bodyLinks_; }

  // After dWorldStep: adds the forces on the feet to their robots' FootLoad, then removes the joints.
  void finish();

 private:
  struct FootSide {
    NaoBody* robot = nullptr;
    int foot = -1;            // 0 left, 1 right, 2 left toe, 3 right toe (type 4), -1 not a foot
    bool footIsFirst = true;  // the foot is the joint's first body (force f1), else f2
  };
  // A contact joint that touches one or two feet (a foot may step on another robot's foot).
  struct FootContact {
    dJointFeedback feedback{};
    std::array<FootSide, 2> sides{};
    dVector3 position{};
  };

  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void touch(dGeomID a, dGeomID b);

  dWorldID world_;
  dSpaceID space_;
  dJointGroupID group_;
  std::deque<FootContact> feet_;
  NaoBody* ballToucher_ = nullptr;  // stable addresses: ODE writes into the feedback during the step
  std::vector<RobotTouch> robotTouches_;
  std::vector<std::pair<dBodyID, dBodyID>> bodyLinks_;
};

}  // namespace roost::sim
