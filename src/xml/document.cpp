#include "roost/xml/document.hpp"

#include "error_collector.hpp"

#include <libxml/parser.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace roost::xml {

using detail::ErrorCollector;

std::optional<Document> parse(std::string_view text, const std::string& file, const Report& report) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    report({file, 0, "the text is too large to parse (" + std::to_string(text.size()) + " bytes)", false});
    return std::nullopt;
  }
  detail::initParser();
  xmlDoc* doc = nullptr;
  std::vector<Problem> problems;
  {
    ErrorCollector collector(file, "malformed XML: ");
    doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), file.c_str(), nullptr,
                        XML_PARSE_NONET | XML_PARSE_BIG_LINES);
    problems = std::move(collector.problems);
  }
  Document document(file, doc);  // owns the document before anything may throw
  bool failed = doc == nullptr;
  for (auto& p : problems) {
    failed = failed || !p.warning;
    report(std::move(p));
  }
  if (failed) {
    // libxml2 says nothing about a text without any element.
    const bool blank = text.find_first_not_of(" \t\r\n") == std::string_view::npos;
    if (problems.empty())
      report({file, blank ? 1 : 0, blank ? "malformed XML: Document is empty" : "malformed XML", false});
    return std::nullopt;
  }
  if (document.root() == nullptr) {
    report({file, 0, "the document has no root element", false});
    return std::nullopt;
  }
  return document;
}

std::optional<Document> load(const std::string& path, const Report& report) {
  const auto text = readFile(path, report);
  if (!text) return std::nullopt;
  return parse(*text, path, report);
}

std::optional<std::string> readFile(const std::string& path, const Report& report) {
  std::string error;
  auto text = readFile(path, &error);
  if (!text) report({path, 0, "cannot read the file: " + error, false});
  return text;
}

std::optional<std::string> readFile(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    if (error) *error = "read error";
    return std::nullopt;
  }
  return text.str();
}

}  // namespace roost::xml
