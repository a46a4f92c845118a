#include "xml_reader.hpp"

namespace roost::strategy::detail {

XmlReader::XmlReader(std::string file, std::vector<Diagnostic>& out)
    : out_(&out), reader_(std::move(file), xml::collectInto(out)) {}

std::optional<xml::Document> XmlReader::parse(std::string_view text) const {
  return xml::parse(text, file(), xml::collectInto(*out_));
}

std::optional<xml::Document> XmlReader::load() const {
  return xml::load(file(), xml::collectInto(*out_));
}

std::optional<std::string> XmlReader::readFile() const {
  return xml::readFile(file(), xml::collectInto(*out_));
}

double XmlReader::number(const xmlNode* node, const char* attr, std::optional<double> fallback, double lo,
                         double hi) const {
  if (!fallback) return reader_.requiredNumber(node, attr, lo, hi);
  return reader_.number(node, attr, lo, hi).value_or(*fallback);
}

}  // namespace roost::strategy::detail
