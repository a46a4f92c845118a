#include "roost/server/monitor_scene.hpp"

#include <fmt/format.h>

#include <tuple>

namespace roost::server {

namespace detail {
extern const char* const kStaticSceneFull;
extern const char* const kStaticSceneUpdate;
}  // namespace detail

namespace {

using robot::BodyPartId;

// The robot's parts in the order rcssserver3d sends them, each with the node under its transform.
struct PartNode {
  BodyPartId part;
  const char* full;    // with {t} for the robot type, {n} for the uniform number, {s} for Left/Right
  const char* update;  // the same subtree in an update
};

constexpr const char* kMeshTurn =
    "(SLT -1 3.82137e-15 8.74228e-08 -0 8.74228e-08 4.37114e-08 1 0 0 1 -4.37114e-08 0 0 0 0 1)";
constexpr const char* kJointSphere =
    "(nd SMN (setVisible 1) (load StdUnitSphere) (sSc 0.01 0.01 0.01) (sMat matYellow))";
constexpr const char* kAnkleSphere =
    "(nd SMN (setVisible 1) (load StdUnitSphere) (sSc 0.01 0.01 0.01) (sMat matRed))";

std::string mesh(const std::string& model, const std::string& scale, const std::string& materials) {
  return "(nd StaticMesh (setVisible 1) (load models/" + model + ") (sSc " + scale + " " + scale + " " +
         scale + ")(resetMaterials " + materials + "))";
}

std::string turnedMesh(const std::string& meshNode) {
  return std::string("(nd TRF ") + kMeshTurn + meshNode + ")";
}

// Full-scene children of each part transform.
std::string partChildren(BodyPartId part, const MonitorRobot& r) {
  const std::string t = std::to_string(r.robotType);
  const std::string side = r.side == protocol::Side::kRight ? "matRight" : "matLeft";
  const std::string num = "matNum" + std::to_string(r.unum);
  switch (part) {
    case BodyPartId::kTorso:
      return turnedMesh(
                 mesh("naobody" + t + ".obj", "0.1", num + " " + side + " matType" + t + " naowhite")) +
             "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd SMN (setVisible 0) (setTransparent) (load "
             "StdUnitCylinder 1 1) (sSc 0.2 0.2 0.02) (sMat matSelect)))";
    case BodyPartId::kNeck:
      return "(nd SMN (setVisible 1) (load StdCapsule 0.015 0.08) (sSc 1 1 1) (sMat matDarkGrey))";
    case BodyPartId::kHead:
      return turnedMesh(mesh("naohead.obj", "0.1", side + " naoblack naogrey naowhite"));
    case BodyPartId::kRUpperArm:
      return mesh("rupperarm" + t + ".obj", "0.07", side + " matType" + t + " naowhite");
    case BodyPartId::kLUpperArm:
      return mesh("lupperarm" + t + ".obj", "0.07", side + " matType" + t + " naowhite");
    case BodyPartId::kRLowerArm:
      return mesh("rlowerarm.obj", "0.05", side + " naowhite");
    case BodyPartId::kLLowerArm:
      return mesh("llowerarm.obj", "0.05", side + " naowhite");
    case BodyPartId::kRThigh:
      return mesh("rthigh.obj", "0.07", num + " " + side + " naowhite");
    case BodyPartId::kLThigh:
      return mesh("lthigh.obj", "0.07", side + " naowhite");
    case BodyPartId::kRShank:
      return mesh("rshank" + t + ".obj", "0.08", side + " matType" + t + " naowhite");
    case BodyPartId::kLShank:
      return mesh("lshank" + t + ".obj", "0.08", side + " matType" + t + " naowhite");
    case BodyPartId::kRFoot:
      return mesh("rfoot.obj", "0.08", side + " naowhite");
    case BodyPartId::kLFoot:
      return mesh("lfoot.obj", "0.08", side + " naowhite");
    case BodyPartId::kRAnkle:
    case BodyPartId::kLAnkle:
      return kAnkleSphere;
    default:
      return kJointSphere;
  }
}

const char* partChildrenUpdate(BodyPartId part) {
  switch (part) {
    case BodyPartId::kTorso:
      return "(nd(nd StaticMesh))(nd(nd SMN))";
    case BodyPartId::kHead:
      return "(nd(nd StaticMesh))";
    case BodyPartId::kRUpperArm:
    case BodyPartId::kLUpperArm:
    case BodyPartId::kRLowerArm:
    case BodyPartId::kLLowerArm:
    case BodyPartId::kRThigh:
    case BodyPartId::kLThigh:
    case BodyPartId::kRShank:
    case BodyPartId::kLShank:
    case BodyPartId::kRFoot:
    case BodyPartId::kLFoot:
      return "(nd StaticMesh)";
    default:
      return "(nd SMN)";
  }
}

constexpr std::array<BodyPartId, robot::kBodyPartCount> kSendOrder{
    BodyPartId::kTorso,     BodyPartId::kNeck,   BodyPartId::kHead,      BodyPartId::kRShoulder,
    BodyPartId::kRUpperArm, BodyPartId::kRElbow, BodyPartId::kRLowerArm, BodyPartId::kLShoulder,
    BodyPartId::kLUpperArm, BodyPartId::kLElbow, BodyPartId::kLLowerArm, BodyPartId::kRHip1,
    BodyPartId::kRHip2,     BodyPartId::kRThigh, BodyPartId::kRShank,    BodyPartId::kRAnkle,
    BodyPartId::kRFoot,     BodyPartId::kLHip1,  BodyPartId::kLHip2,     BodyPartId::kLThigh,
    BodyPartId::kLShank,    BodyPartId::kLAnkle, BodyPartId::kLFoot};

void appendNumber(std::string& out, double v) {
  if (v == 0) v = 0;  // no "-0"
  fmt::format_to(std::back_inserter(out), "{:g}", v);
}

void appendBallFull(std::string& out, const Eigen::Vector3d& ball) {
  out += "(nd TRF ";
  appendMatrix(out, Eigen::Isometry3d(Eigen::Translation3d(ball)));
  out += mesh("soccerball.obj", "0.042", "soccerball_rcs-soccerball.png") + ")";
}

void appendBallUpdate(std::string& out, const Eigen::Vector3d& ball) {
  out += "(nd ";
  appendMatrix(out, Eigen::Isometry3d(Eigen::Translation3d(ball)));
  out += "(nd StaticMesh))";
}

void appendRobot(std::string& out, const MonitorRobot& r, bool full) {
  out += full ? "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)" : "(nd";
  for (const BodyPartId part : kSendOrder) {
    out += full ? "(nd TRF " : "(nd ";
    appendMatrix(out, r.parts[robot::index(part)]);
    out += full ? partChildren(part, r) : std::string(partChildrenUpdate(part));
    out += ")";
  }
  out += ")";
}

}  // namespace

void appendMatrix(std::string& out, const Eigen::Isometry3d& pose) {
  out += "(SLT";
  const Eigen::Matrix4d m = pose.matrix();
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      out.push_back(' ');
      appendNumber(out, m(row, col));
    }
  }
  out += ")";
}

void MonitorStream::write(const MonitorFrame& f, std::string& out) {
  std::vector<std::tuple<int, protocol::Side, int>> robots;
  for (const auto& r : f.robots)
    robots.emplace_back(r.unum, r.side, r.robotType);
  const bool full = !sent_ || robots != robots_;

  out += "(";
  if (!sent_) {
    out +=
        "(FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)(GoalHeight 0.8)"
        "(BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)(BallRadius 0.042)"
        "(BallMass 0.026)(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)(RuleHalfTime 300)"
        "(PassModeMinOppBallDist 1)(PassModeDuration 4)(play_modes";
    for (const auto name : protocol::kPlayModeNames) {
      out.push_back(' ');
      out += name;
    }
    out += ")";
  }
  out += "(time ";
  appendNumber(out, f.time);
  out += ")";
  if (!f.teamLeft.empty() && (!sent_ || f.teamLeft != teamLeft_)) out += "(team_left " + f.teamLeft + ")";
  if (!f.teamRight.empty() && (!sent_ || f.teamRight != teamRight_))
    out += "(team_right " + f.teamRight + ")";
  if (!sent_ || f.half != half_) out += fmt::format("(half {})", f.half);
  if (!sent_ || f.scoreLeft != scoreLeft_) out += fmt::format("(score_left {})", f.scoreLeft);
  if (!sent_ || f.scoreRight != scoreRight_) out += fmt::format("(score_right {})", f.scoreRight);
  if (!sent_ || f.playMode != playMode_) out += fmt::format("(play_mode {})", static_cast<int>(f.playMode));
  out += ")";

  if (full) {
    out += "(RSG 0 1)(";
    out += detail::kStaticSceneFull;
    appendBallFull(out, f.ball);
  } else {
    out += "(RDS 0 1)(";
    out += detail::kStaticSceneUpdate;
    appendBallUpdate(out, f.ball);
  }
  for (const auto& r : f.robots)
    appendRobot(out, r, full);
  out += ")";

  sent_ = true;
  playMode_ = f.playMode;
  half_ = f.half;
  scoreLeft_ = f.scoreLeft;
  scoreRight_ = f.scoreRight;
  teamLeft_ = f.teamLeft;
  teamRight_ = f.teamRight;
  robots_ = std::move(robots);
}

}  // namespace roost::server
