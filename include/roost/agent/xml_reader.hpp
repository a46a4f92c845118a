#pragma once
// Small helpers over libxml2 for the agent's configuration files: parse with line numbers, read typed
// attributes, and report errors as "FILE:LINE: message".

#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>

namespace roost::agent {

struct XmlDocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, XmlDocDeleter>;

class XmlReader {
 public:
  // Parses the file without network access; throws ConfigError naming the file and line on malformed XML.
  explicit XmlReader(std::string path);

  xmlNode* root() const;
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const xmlNode* node, const std::string& message) const;
  std::optional<std::string> attribute(const xmlNode* node, const char* name) const;
  std::string requiredAttribute(const xmlNode* node, const char* name) const;
  // Whole numbers and finite reals only, within [min, max]; anything else fails naming the attribute.
  std::optional<int> intAttribute(const xmlNode* node, const char* name, int min, int max) const;
  std::optional<double> doubleAttribute(const xmlNode* node, const char* name, double min, double max) const;

 private:
  std::string path_;
  XmlDocPtr doc_;
};

bool isElement(const xmlNode* node, const char* name);

}  // namespace roost::agent
