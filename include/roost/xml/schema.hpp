#pragma once
// An XML Schema (XSD) compiled once, and documents checked against it; every mismatch is a Problem at the
// line of the element it concerns.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "roost/xml/document.hpp"
#include "roost/xml/problem.hpp"

struct _xmlSchema;

namespace roost::xml {

class Schema {
 public:
  // nullopt after reporting why the schema text (named `name` in problems) does not compile.
  static std::optional<Schema> compile(std::string_view xsd, const std::string& name, const Report& report);

  // Whether the document matches; each mismatch is reported as libxml2 words it ("Element 'x': ..."), or
  // "does not match the schema" when libxml2 gave no reason.
  bool validate(const Document& document, const Report& report) const;

 private:
  explicit Schema(std::shared_ptr<_xmlSchema> schema) : schema_(std::move(schema)) {}
  std::shared_ptr<_xmlSchema> schema_;
};

}  // namespace roost::xml
