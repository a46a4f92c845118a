#pragma once
// What an agent tells the server in one message (effectors), as plain values.

#include <array>
#include <optional>
#include <string>

#include "roost/robot/joints.hpp"

namespace roost::protocol {

struct SceneRequest {
  std::string path;                 // rsg/agent/nao/nao.rsg or rsg/agent/nao/nao_hetero.rsg
  std::optional<int> robotType;     // 0-4 with nao_hetero.rsg
};

struct InitRequest {
  int unum = 0;  // 0: the server assigns one
  std::string teamName;
};

struct BeamRequest {
  double x = 0, y = 0, rotDeg = 0;  // the team's own frame
};

struct Action {
  std::optional<SceneRequest> scene;
  std::optional<InitRequest> init;
  std::optional<BeamRequest> beam;
  std::array<std::optional<double>, robot::kMaxJointCount> jointVelocities{};  // rad/s, (he1 V) ... (rle6 V)
  std::optional<std::string> say;
  bool syn = false;
};

}  // namespace roost::protocol
