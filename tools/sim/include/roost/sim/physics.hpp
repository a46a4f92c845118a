#pragma once
// rcssserver3d's physics parameters (spark.rb, plugin/odeimps/, the nao rsg files), as PROTOCOL.md lists
// them.

namespace roost::sim::physics {

inline constexpr double kStep = 0.02;  // exactly one dWorldStep of 20 ms per cycle
inline constexpr double kGravity = -9.81;
inline constexpr double kWorldCfm = 1e-5;
inline constexpr double kWorldErp = 0.2;
inline constexpr double kContactSurfaceLayer = 0.001;
inline constexpr int kMaxContactsPerPair = 4;

// Surfaces; two touching surfaces are mixed as rcssserver3d's ContactJointHandler does (see contacts.cpp).
inline constexpr double kRobotSoftErp = 0.6, kRobotSoftCfm = 1e-4, kRobotSlip = 0.005;
inline constexpr double kGroundSlip = 0.1, kGroundSoftErp = 0.2;
inline constexpr double kBallBounce = 0.8, kBallBounceVel = 0.8, kBallSlip = 0.6, kBallSoftErp = 0.5,
                        kBallSoftCfm = 0.05;

inline constexpr double kRobotLinearDrag = 0.01, kRobotAngularDrag = 0.01;

inline constexpr double kMotorMaxForce = 10;
inline constexpr double kJointCfm = 1e-8, kStopCfm = 1e-8, kStopErp = 0.8, kFudgeFactor = 1e-5,
                        kStopBounce = 1;

inline constexpr double kBallRadius = 0.042, kBallMass = 0.026;
inline constexpr double kBallLinearDrag = 0.01, kBallAngularDrag = 0.00005;

}  // namespace roost::sim::physics
