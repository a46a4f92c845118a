#pragma once
// The agent's configuration files read with the shared xml helper in the throw style: the first problem
// throws ConfigError "FILE:LINE: message".

#include <libxml/tree.h>

#include <optional>
#include <string>

#include "roost/xml/document.hpp"
#include "roost/xml/reader.hpp"

namespace roost::agent {

class XmlReader {
 public:
  // Parses the file without network access; throws ConfigError naming the file and line on malformed XML.
  explicit XmlReader(std::string path);

  const xmlNode* root() const { return doc_->root(); }
  const std::string& path() const { return reader_.file(); }

  [[noreturn]] void fail(const xmlNode* node, const std::string& message) const;
  std::optional<std::string> attribute(const xmlNode* node, const char* name) const;
  std::string requiredAttribute(const xmlNode* node, const char* name) const;
  // Whole numbers and finite reals only, within [min, max]; anything else fails naming the attribute.
  std::optional<int> intAttribute(const xmlNode* node, const char* name, int min, int max) const {
    return reader_.integer(node, name, min, max);
  }
  std::optional<double> doubleAttribute(const xmlNode* node, const char* name, double min, double max) const {
    return reader_.number(node, name, min, max);
  }
  // "true" or "false"; anything else fails naming the attribute.
  std::optional<bool> boolAttribute(const xmlNode* node, const char* name) const {
    return reader_.boolean(node, name);
  }

 private:
  xml::Reader reader_;
  std::optional<xml::Document> doc_;
};

bool isElement(const xmlNode* node, const char* name);

}  // namespace roost::agent
