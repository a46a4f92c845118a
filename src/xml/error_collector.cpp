#include "error_collector.hpp"

#include <libxml/globals.h>
#include <libxml/parser.h>

#include <mutex>

namespace roost::xml::detail {
namespace {

constexpr std::size_t kMaxProblems = 50;  // a broken file can make libxml2 repeat itself

}  // namespace

ErrorCollector::ErrorCollector(const std::string& file, std::string prefix)
    : file_(file),
      prefix_(std::move(prefix)),
      previous_(xmlStructuredError),
      previousContext_(xmlStructuredErrorContext) {
  xmlSetStructuredErrorFunc(this, &ErrorCollector::handle);
}

ErrorCollector::~ErrorCollector() {
  xmlSetStructuredErrorFunc(previousContext_, previous_);
}

void ErrorCollector::handle(void* data, xmlErrorPtr error) {
  auto* self = static_cast<ErrorCollector*>(data);
  if (self == nullptr || error == nullptr || self->problems.size() >= kMaxProblems) return;
  std::string message = error->message != nullptr ? error->message : "error";
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  self->problems.push_back(
      {self->file_, error->line, self->prefix_ + message, error->level == XML_ERR_WARNING});
}

void initParser() {
  static std::once_flag once;
  std::call_once(once, [] { xmlInitParser(); });
}

}  // namespace roost::xml::detail
