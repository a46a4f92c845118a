#include "roost/xml/document.hpp"

#include <libxml/globals.h>
#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <vector>

namespace roost::xml {
namespace {

constexpr std::size_t kMaxProblems = 50;  // a broken file can make libxml2 repeat itself

// libxml2's errors while an object of this class is alive, kept here: the Report may throw, which must not
// happen inside libxml2's C code, so it is called only after the parser returned.
class ErrorCollector {
 public:
  explicit ErrorCollector(const std::string& file)
      : file_(file), previous_(xmlStructuredError), previousContext_(xmlStructuredErrorContext) {
    xmlSetStructuredErrorFunc(this, &ErrorCollector::handle);
  }
  // Puts back whatever handler another part of the process had set.
  ~ErrorCollector() { xmlSetStructuredErrorFunc(previousContext_, previous_); }
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  std::vector<Problem> problems;

 private:
  static void handle(void* data, xmlErrorPtr error) {
    auto* self = static_cast<ErrorCollector*>(data);
    if (self == nullptr || error == nullptr || self->problems.size() >= kMaxProblems) return;
    std::string message = error->message != nullptr ? error->message : "error";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      message.pop_back();
    self->problems.push_back(
        {self->file_, error->line, "malformed XML: " + message, error->level == XML_ERR_WARNING});
  }

  const std::string& file_;
  xmlStructuredErrorFunc previous_;
  void* previousContext_;
};

void initParser() {
  static std::once_flag once;
  std::call_once(once, [] { xmlInitParser(); });
}

}  // namespace

std::optional<Document> parse(std::string_view text, const std::string& file, const Report& report) {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    report({file, 0, "the text is too large to parse (" + std::to_string(text.size()) + " bytes)", false});
    return std::nullopt;
  }
  initParser();
  xmlDoc* doc = nullptr;
  std::vector<Problem> problems;
  {
    ErrorCollector collector(file);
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
  std::string error;
  const auto text = readFile(path, &error);
  if (!text) {
    report({path, 0, "cannot read the file: " + error, false});
    return std::nullopt;
  }
  return parse(*text, path, report);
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
