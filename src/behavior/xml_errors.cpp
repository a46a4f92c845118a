#include "xml_errors.hpp"

#include <libxml/globals.h>
#include <libxml/parser.h>

#include <mutex>

namespace roost::behavior::detail {

XmlErrorCollector::XmlErrorCollector(std::string file, std::vector<Diagnostic>& out)
    : file_(std::move(file)),
      out_(&out),
      previous_(xmlStructuredError),
      previousContext_(xmlStructuredErrorContext) {
  xmlSetStructuredErrorFunc(this, &XmlErrorCollector::handle);
}

// Puts back whatever handler another module of the process had set.
XmlErrorCollector::~XmlErrorCollector() {
  xmlSetStructuredErrorFunc(previousContext_, previous_);
}

void XmlErrorCollector::handle(void* data, xmlErrorPtr error) {
  auto* self = static_cast<XmlErrorCollector*>(data);
  if (self == nullptr || error == nullptr) return;
  std::string message = error->message != nullptr ? error->message : "XML error";
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  // A broken file can make libxml2 repeat itself; a handful of errors says all there is to say.
  if (self->out_->size() >= 50) return;
  self->out_->push_back({self->file_, error->line, message, error->level == XML_ERR_WARNING});
}

void initXml() {
  static std::once_flag once;
  std::call_once(once, [] { xmlInitParser(); });
}

}  // namespace roost::behavior::detail
