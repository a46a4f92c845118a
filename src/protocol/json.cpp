#include "roost/protocol/json.hpp"

#include <nlohmann/json.hpp>

#include "roost/robot/joints.hpp"

namespace roost::protocol {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json pol(const Polar& p) {
  return json::array({p.distance, p.horizontalDeg, p.verticalDeg});
}

json vision(const Vision& v) {
  json see = json::object();
  json flags = json::object(), posts = json::object();
  for (const auto& l : v.landmarks) {
    const std::string name(kLandmarkNames[static_cast<std::size_t>(l.id)]);
    (name[0] == 'F' ? flags : posts)[name] = pol(l.pos);
  }
  if (!flags.empty()) see["flags"] = flags;
  if (!posts.empty()) see["goalPosts"] = posts;
  if (v.ball) see["ball"] = pol(*v.ball);
  if (!v.players.empty()) {
    json players = json::array();
    for (const auto& p : v.players) {
      json parts = json::object();
      for (const auto& part : p.parts)
        parts[std::string(kPlayerPartNames[static_cast<std::size_t>(part.part)])] = pol(part.pos);
      players.push_back({{"team", p.team}, {"id", p.id}, {"parts", parts}});
    }
    see["players"] = players;
  }
  if (!v.lines.empty()) {
    json lines = json::array();
    for (const auto& l : v.lines)
      lines.push_back(json::array({pol(l.begin), pol(l.end)}));
    see["lines"] = lines;
  }
  if (v.myPos) see["myPos"] = vec(*v.myPos);
  if (v.myOrienDeg) see["myOrien"] = *v.myOrienDeg;
  if (v.ballPos) see["ballPos"] = vec(*v.ballPos);
  return see;
}

}  // namespace

std::string perceptionToJson(const Perception& p) {
  json j = json::object();
  if (p.time) j["time"] = *p.time;
  if (p.gameState) {
    const GameState& gs = *p.gameState;
    json g = json::object();
    if (gs.unum) g["unum"] = *gs.unum;
    if (gs.side != Side::kUnknown) g["team"] = std::string(sideName(gs.side));
    if (gs.scoreLeft) g["scoreLeft"] = *gs.scoreLeft;
    if (gs.scoreRight) g["scoreRight"] = *gs.scoreRight;
    if (gs.gameTime) g["gameTime"] = *gs.gameTime;
    if (!gs.playModeName.empty()) {
      g["playMode"] = gs.playModeName;
    } else if (gs.playMode) {
      g["playMode"] = std::string(playModeName(*gs.playMode));
    }
    j["gameState"] = g;
  }
  if (!p.heard.empty()) {
    json hear = json::array();
    for (const auto& h : p.heard) {
      json m = {{"team", h.team}, {"time", h.time}, {"self", h.self}};
      if (!h.self) m["direction"] = h.directionDeg;
      m["message"] = h.message;
      hear.push_back(m);
    }
    j["hear"] = hear;
  }
  if (p.gyroDegPerSec) j["gyro"] = vec(*p.gyroDegPerSec);
  if (p.acceleration) j["accelerometer"] = vec(*p.acceleration);
  json joints = json::object();
  for (std::size_t i = 0; i < p.jointAnglesDeg.size(); ++i) {
    if (p.jointAnglesDeg[i]) joints[std::string(robot::kJoints[i].perceptor)] = *p.jointAnglesDeg[i];
  }
  if (!joints.empty()) j["joints"] = joints;
  if (!p.forces.empty()) {
    json feet = json::object();
    for (const auto& f : p.forces)
      feet[f.name] = {{"center", vec(f.center)}, {"force", vec(f.force)}};
    j["footForces"] = feet;
  }
  if (p.vision) j["see"] = vision(*p.vision);
  // Hear messages and team names may hold any byte; replace invalid UTF-8 rather than throw.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace roost::protocol
