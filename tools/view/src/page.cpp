#include "roost/view/page.hpp"

#include <stdexcept>
#include <string_view>

#include "view_page_template.hpp"

namespace roost::view {
namespace {

void replaceOnce(std::string& text, std::string_view marker, std::string_view with) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("page template has no " + std::string(marker));
  text.replace(at, marker.size(), with);
}

// JSON inside <script>: "</" would end the element, and U+2028/9 are fine in JSON but not in old JS.
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else if (json[i] == '<' && json.compare(i, 4, "<!--") == 0) {
      out += "\\u003c";
    } else {
      out += json[i];
    }
  }
  return out;
}

}  // namespace

std::string renderPage(const nlohmann::json& data) {
  std::string page = embedded::kHtml;
  // The data goes in last, so that a marker inside it (a team name) is never replaced.
  replaceOnce(page, "/*@ROOST_CSS@*/", embedded::kCss);
  replaceOnce(page, "/*@ROOST_JS@*/", embedded::kJs);
  replaceOnce(page, "@ROOST_DATA@",
              scriptSafe(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return page;
}

}  // namespace roost::view
