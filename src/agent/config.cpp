#include "roost/agent/config.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "roost/agent/xml_reader.hpp"

namespace roost::agent {

PlayerConfig AgentConfig::player(int unum) const {
  if (auto it = players.find(unum); it != players.end()) return it->second;
  PlayerConfig p;
  p.unum = unum;
  p.playerClass = "field";
  // Spread unknown players over the own half so that they never beam onto the same spot.
  p.beamX = -2.0 - 1.2 * ((unum - 1) % 11);
  p.beamY = ((unum % 2) ? 1.0 : -1.0) * (1.0 + 0.8 * ((unum - 1) % 5));
  return p;
}

AgentConfig loadAgentConfig(const std::string& path) {
  XmlReader xml(path);
  AgentConfig config;
  config.sourceFile = path;
  const auto dir = std::filesystem::path(path).parent_path();
  config.confDir = (dir.empty() ? std::filesystem::current_path() : dir).string();
  const xmlNode* root = xml.root();
  if (!isElement(root, "agent")) xml.fail(root, "the root element must be <agent>");

  for (const xmlNode* node = root->children; node; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    if (isElement(node, "controller")) {
      config.controllerGain = xml.doubleAttribute(node, "gain", 0.01, 1000.0).value_or(config.controllerGain);
    } else if (isElement(node, "players")) {
      for (const xmlNode* p = node->children; p; p = p->next) {
        if (p->type != XML_ELEMENT_NODE) continue;
        if (!isElement(p, "player"))
          xml.fail(p, fmt::format("unexpected <{}> in <players>", reinterpret_cast<const char*>(p->name)));
        PlayerConfig player;
        xml.requiredAttribute(p, "unum");
        player.unum = *xml.intAttribute(p, "unum", 1, 11);
        player.robotType = xml.intAttribute(p, "type", 0, 4).value_or(0);
        player.playerClass = xml.attribute(p, "class").value_or("field");
        xml.requiredAttribute(p, "x");
        player.beamX = *xml.doubleAttribute(p, "x", -15.0, 0.0);
        player.beamY = xml.doubleAttribute(p, "y", -10.0, 10.0).value_or(0.0);
        player.beamRotDeg = xml.doubleAttribute(p, "rot", -180.0, 180.0).value_or(0.0);
        if (config.players.count(player.unum)) {
          xml.fail(p, fmt::format("uniform number {} appears twice", player.unum));
        }
        config.players[player.unum] = player;
      }
    } else if (isElement(node, "strategy")) {
      config.strategyFile = (std::filesystem::path(config.confDir) / xml.requiredAttribute(node, "file"))
                                .lexically_normal()
                                .string();
    } else if (isElement(node, "get-up")) {
      for (const auto& [attribute, name] :
           {std::pair{"front", &config.getUpFront}, std::pair{"back", &config.getUpBack}}) {
        const auto script = xml.attribute(node, attribute);
        if (!script) continue;
        const auto file = std::filesystem::path(config.confDir) / "motions" / (*script + ".mot");
        if (script->empty() || !std::filesystem::is_regular_file(file))
          xml.fail(node,
                   fmt::format("<get-up {}>: no motion script '{}' ({})", attribute, *script, file.string()));
        *name = *script;
      }
      config.holdRestWhileRobotAtFeet = xml.doubleAttribute(node, "hold_for_robot_at_feet", 0.0, 10.0);
      config.rollFirstIfRobotAtFeet = xml.boolAttribute(node, "roll_if_robot_at_feet");
      config.rollFirstIfBallAtFeet = xml.boolAttribute(node, "roll_if_ball_at_feet");
      config.rollFirstFromBack = xml.boolAttribute(node, "roll_always");
      config.rollAfterFailedBack = xml.intAttribute(node, "roll_after_failed", -1, 10);
    } else if (isElement(node, "player-classes")) {
      // Read by the behavior module (docs/behavior.md): which tree each player class plays.
    } else {
      xml.fail(node, fmt::format("unexpected <{}> in <agent>", reinterpret_cast<const char*>(node->name)));
    }
  }
  return config;
}

}  // namespace roost::agent
