#pragma once
// Collects libxml2's structured errors as Diagnostics while an object of this class is alive.

#include <libxml/xmlerror.h>

#include <string>
#include <vector>

#include "roost/behavior/diagnostic.hpp"

namespace roost::behavior::detail {

class XmlErrorCollector {
 public:
  XmlErrorCollector(std::string file, std::vector<Diagnostic>& out);
  ~XmlErrorCollector();
  XmlErrorCollector(const XmlErrorCollector&) = delete;
  XmlErrorCollector& operator=(const XmlErrorCollector&) = delete;

  // The handler for libxml2 (data is the collector).
  static void handle(void* data, xmlErrorPtr error);

 private:
  std::string file_;
  std::vector<Diagnostic>* out_;
  xmlStructuredErrorFunc previous_;
  void* previousContext_;
};

// libxml2's parser set-up, done once per process.
void initXml();

}  // namespace roost::behavior::detail
