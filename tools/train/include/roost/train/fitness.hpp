#pragma once
// Fitness of a gait in the in-process simulation, driven as the agent drives a robot: a MotionSystem with
// the gait (parsed from its conf/gaits text by the motion module's loader) is fed the simulator's
// perception every 20 ms cycle and its joint velocities are sent back. A trial: the Nao is beamed (with
// the simulator's beam noise when noise is on) in the stand posture, stands `settle` s, then the gait is
// asked for at full request for `duration` s. Distances are measured in the robot's own frame at the
// start of the walk (its heading after the noisy beam). A torso below `fallHeight` ends the trial as a
// fall.
//
// Per task (progress - driftCost * drift - fallPenalty if it fell):
//   forward:  progress = metres along the start heading; drift = |metres sideways|
//   sideways: progress = metres to the left; drift = |metres along the heading|
//   turning:  progress = radians turned counter-clockwise; drift = |metres moved|
//   curve:    progress = metres of arc along the left circle of `radius` through the start (radius x
//             angle swept about its centre); drift = |distance from the circle|
//   kick:     the ball is put 0.12 m ahead of the left foot's centre when the walk starts; progress =
//             metres the ball moved along the heading; drift = |metres it moved sideways|

#include <cstdint>
#include <vector>

#include "roost/motion/gait.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/protocol/perception.hpp"
#include "roost/train/config.hpp"

namespace roost::train {

// The motion layer's input from a perception as the simulator writes it, for in-process trials without a
// world model: joint angles in radians (a missing one 0), gyro and accelerometer as sent, the perception's
// time or else `fallbackTime`.
motion::MotionInput motionInputFrom(const protocol::Perception& p, double fallbackTime);

struct TrialResult {
  double fitness = 0;
  double progress = 0;
  double drift = 0;
  bool fell = false;
  double simSeconds = 0;        // simulated, settle included (a fall ends the trial early)
  int selfCollisionCycles = 0;  // walking cycles with two non-neighbour parts touching (when counted)
};

struct Evaluation {
  double fitness = 0;   // mean over the trials
  double progress = 0;  // mean
  double drift = 0;     // mean
  double falls = 0;     // trials that fell
  double simSeconds = 0;
};

// countSelfCollisions: also count the cycles in which the robot touches itself (the self-collision foul);
// off in training, where it would only cost time.
TrialResult runTrial(const FitnessConfig& config, const motion::Gait& gait, std::uint64_t seed,
                     bool countSelfCollisions = false);

// The mean over one trial per seed.
Evaluation evaluateGait(const FitnessConfig& config, const motion::Gait& gait,
                        const std::vector<std::uint64_t>& seeds);

}  // namespace roost::train
