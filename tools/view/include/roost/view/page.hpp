#pragma once
// The self-contained viewer page: the template of tools/view/page/ (embedded at build time) with the match
// data inline.

#include <string>

#include <nlohmann/json.hpp>

namespace roost::view {

// The whole HTML page for `data` (MatchEncoder::finish, or an object with only "error" set).
std::string renderPage(const nlohmann::json& data);

}  // namespace roost::view
