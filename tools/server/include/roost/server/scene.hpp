#pragma once
// Which robot a (scene ...) request asks for, as rcssserver3d accepts it.

#include <string>
#include <variant>

#include "roost/protocol/action.hpp"

namespace roost::server {

// The robot type 0-4, or the reason the request is refused.
std::variant<int, std::string> robotTypeForScene(const protocol::SceneRequest& scene);

}  // namespace roost::server
