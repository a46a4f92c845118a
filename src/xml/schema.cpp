#include "roost/xml/schema.hpp"

#include <libxml/xmlschemas.h>

#include <limits>
#include <vector>

#include "error_collector.hpp"

namespace roost::xml {

std::optional<Schema> Schema::compile(std::string_view xsd, const std::string& name, const Report& report) {
  if (xsd.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    report({name, 0, "the schema is too large", false});
    return std::nullopt;
  }
  detail::initParser();
  xmlSchemaPtr schema = nullptr;
  std::vector<Problem> problems;
  {
    detail::ErrorCollector collector(name, "schema: ");
    xmlSchemaParserCtxtPtr parser = xmlSchemaNewMemParserCtxt(xsd.data(), static_cast<int>(xsd.size()));
    if (parser != nullptr) {
      schema = xmlSchemaParse(parser);
      xmlSchemaFreeParserCtxt(parser);
    }
    problems = std::move(collector.problems);
  }
  std::shared_ptr<_xmlSchema> owned(schema, [](xmlSchemaPtr s) {
    if (s != nullptr) xmlSchemaFree(s);
  });
  for (auto& p : problems)
    report(std::move(p));
  if (schema == nullptr) {
    if (problems.empty()) report({name, 0, "schema: does not compile", false});
    return std::nullopt;
  }
  return Schema(std::move(owned));
}

bool Schema::validate(const Document& document, const Report& report) const {
  std::vector<Problem> problems;
  int result = -1;
  {
    detail::ErrorCollector collector(document.file(), "");
    xmlSchemaValidCtxtPtr validator = xmlSchemaNewValidCtxt(schema_.get());
    if (validator != nullptr) {
      xmlSchemaSetValidStructuredErrors(validator, &detail::ErrorCollector::handle, &collector);
      result = xmlSchemaValidateDoc(validator, document.doc_.get());
      xmlSchemaFreeValidCtxt(validator);
    }
    problems = std::move(collector.problems);
  }
  bool anyError = false;
  for (auto& p : problems) {
    anyError = anyError || !p.warning;
    report(std::move(p));
  }
  if (result != 0 && !anyError) report({document.file(), 0, "does not match the schema", false});
  return result == 0 && !anyError;
}

}  // namespace roost::xml
