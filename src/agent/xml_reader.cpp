#include "roost/agent/xml_reader.hpp"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "roost/agent/config.hpp"

namespace roost::agent {

namespace {

void silenceLibxml(void*, const char*, ...) {}

}  // namespace

XmlReader::XmlReader(std::string path) : path_(std::move(path)) {
  xmlSetGenericErrorFunc(nullptr, silenceLibxml);
  doc_.reset(xmlReadFile(path_.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  if (!doc_) {
    const xmlError* err = xmlGetLastError();
    if (err && err->message) {
      std::string message = err->message;
      while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
      if (err->code == XML_IO_LOAD_ERROR || err->line == 0) {
        throw ConfigError(path_ + ": cannot read the file (" + message + ")");
      }
      throw ConfigError(path_ + ":" + std::to_string(err->line) + ": malformed XML: " + message);
    }
    throw ConfigError(path_ + ": cannot read the file");
  }
  if (!xmlDocGetRootElement(doc_.get())) throw ConfigError(path_ + ": the document has no root element");
}

xmlNode* XmlReader::root() const {
  return xmlDocGetRootElement(doc_.get());
}

void XmlReader::fail(const xmlNode* node, const std::string& message) const {
  throw ConfigError(path_ + ":" + std::to_string(node ? xmlGetLineNo(node) : 0) + ": " + message);
}

std::optional<std::string> XmlReader::attribute(const xmlNode* node, const char* name) const {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!value) return std::nullopt;
  std::string result(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return result;
}

std::string XmlReader::requiredAttribute(const xmlNode* node, const char* name) const {
  auto value = attribute(node, name);
  if (!value) {
    fail(node, std::string("<") + reinterpret_cast<const char*>(node->name) + "> needs the attribute '" +
                   name + "'");
  }
  return *value;
}

std::optional<int> XmlReader::intAttribute(const xmlNode* node, const char* name, int min, int max) const {
  auto text = attribute(node, name);
  if (!text) return std::nullopt;
  int value = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, value);
  if (ec != std::errc() || ptr != end)
    fail(node, std::string("'") + name + "' must be a whole number, not '" + *text + "'");
  if (value < min || value > max) {
    fail(node, std::string("'") + name + "' = " + *text + " is outside [" + std::to_string(min) + ", " +
                   std::to_string(max) + "]");
  }
  return value;
}

std::optional<double> XmlReader::doubleAttribute(const xmlNode* node, const char* name, double min,
                                                 double max) const {
  auto text = attribute(node, name);
  if (!text) return std::nullopt;
  double value = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    fail(node, std::string("'") + name + "' must be a finite number, not '" + *text + "'");
  }
  if (value < min || value > max) {
    fail(node, std::string("'") + name + "' = " + *text + " is outside [" + std::to_string(min) + ", " +
                   std::to_string(max) + "]");
  }
  return value;
}

bool isElement(const xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE && std::strcmp(reinterpret_cast<const char*>(node->name), name) == 0;
}

}  // namespace roost::agent
