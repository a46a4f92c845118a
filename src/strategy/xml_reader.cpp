#include "xml_reader.hpp"

namespace roost::strategy::detail {

XmlReader::XmlReader(std::string file, std::vector<Diagnostic>& out)
    : out_(&out), reader_(std::move(file), [out = &out](xml::Problem p) {
        out->push_back({std::move(p.file), p.line, std::move(p.message), p.warning});
      }) {}

std::optional<xml::Document> XmlReader::parse(std::string_view text) const {
  std::vector<Diagnostic>* out = out_;
  return xml::parse(text, file(), [out](xml::Problem p) {
    out->push_back({std::move(p.file), p.line, std::move(p.message), p.warning});
  });
}

std::optional<xml::Document> XmlReader::load() const {
  std::vector<Diagnostic>* out = out_;
  return xml::load(file(), [out](xml::Problem p) {
    out->push_back({std::move(p.file), p.line, std::move(p.message), p.warning});
  });
}

std::optional<std::string> XmlReader::readFile() const {
  std::string error;
  auto text = xml::readFile(file(), &error);
  if (!text) reader_.errorAt(0, "cannot read the file: " + error);
  return text;
}

double XmlReader::number(const xmlNode* node, const char* attr, std::optional<double> fallback, double lo,
                         double hi) const {
  if (!fallback) return reader_.requiredNumber(node, attr, lo, hi);
  return reader_.number(node, attr, lo, hi).value_or(*fallback);
}

}  // namespace roost::strategy::detail
