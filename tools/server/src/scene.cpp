#include "roost/server/scene.hpp"

namespace roost::server {

std::variant<int, std::string> robotTypeForScene(const protocol::SceneRequest& scene) {
  if (scene.path == "rsg/agent/nao/nao.rsg") {
    if (scene.robotType && *scene.robotType != 0) {
      return "nao.rsg is robot type 0; use nao_hetero.rsg for type " + std::to_string(*scene.robotType);
    }
    return 0;
  }
  if (scene.path == "rsg/agent/nao/nao_hetero.rsg") {
    const int type = scene.robotType.value_or(0);
    if (type < 0 || type > 4) return "robot type " + std::to_string(type) + " does not exist (0-4)";
    return type;
  }
  return "unknown scene '" + scene.path + "' (rsg/agent/nao/nao.rsg or rsg/agent/nao/nao_hetero.rsg N)";
}

}  // namespace roost::server
