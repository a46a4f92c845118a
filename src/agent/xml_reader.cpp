#include "roost/agent/xml_reader.hpp"

#include "roost/agent/config.hpp"
#include "roost/xml/node.hpp"

namespace roost::agent {

namespace {

void throwProblem(xml::Problem problem) {
  if (!problem.warning) throw ConfigError(problem.str());
}

}  // namespace

XmlReader::XmlReader(std::string path)
    : reader_(std::move(path), throwProblem), doc_(xml::load(reader_.file(), throwProblem)) {
  // load() reports every failure to throwProblem; this is only reached with a document.
  if (!doc_) throw ConfigError(reader_.file() + ": cannot read the file");
}

void XmlReader::fail(const xmlNode* node, const std::string& message) const {
  reader_.error(node, message);
  throw ConfigError(reader_.file() + ":" + std::to_string(xml::line(node)) + ": " + message);
}

std::optional<std::string> XmlReader::attribute(const xmlNode* node, const char* name) const {
  return xml::attribute(node, name);
}

std::string XmlReader::requiredAttribute(const xmlNode* node, const char* name) const {
  auto value = attribute(node, name);
  if (!value) fail(node, "<" + std::string(xml::name(node)) + "> needs the attribute '" + name + "'");
  return *value;
}

bool isElement(const xmlNode* node, const char* name) {
  return xml::is(node, name);
}

}  // namespace roost::agent
