#pragma once
// Linear and angular drag on one ODE body, added to its force and torque accumulators before a step.

#include <ode/ode.h>

namespace roost::sim {

inline void addDrag(dBodyID body, double linear, double angular) {
  const dReal* v = dBodyGetLinearVel(body);
  const dReal* w = dBodyGetAngularVel(body);
  dBodyAddForce(body, -linear * v[0], -linear * v[1], -linear * v[2]);
  dBodyAddTorque(body, -angular * w[0], -angular * w[1], -angular * w[2]);
}

}  // namespace roost::sim
