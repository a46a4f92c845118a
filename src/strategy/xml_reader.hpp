#pragma once
// The strategy's XML files (conf/strategy.xml, conf/plays/*.xml) read with the shared xml helper in the
// collect style: every problem is kept (a behavior::Diagnostic is an xml::Problem) with file and line, and
// reading goes on so that one load reports them all.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"
#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"
#include "roost/xml/reader.hpp"

namespace roost::strategy::detail {

using behavior::Diagnostic;

class XmlReader {
 public:
  XmlReader(std::string file, std::vector<Diagnostic>& out);

  // Parses the text; nullopt after reporting why.
  std::optional<xml::Document> parse(std::string_view text) const;
  // Reads the file and parses it.
  std::optional<xml::Document> load() const;
  // The file's text, or nullopt after reporting why.
  std::optional<std::string> readFile() const;

  const std::string& file() const { return reader_.file(); }
  void error(const xmlNode* node, const std::string& message) const { reader_.error(node, message); }
  void warning(const xmlNode* node, const std::string& message) const { reader_.warning(node, message); }
  void errorAt(int line, const std::string& message) const { reader_.errorAt(line, message); }
  bool failed() const { return behavior::hasErrors(*out_); }

  static bool is(const xmlNode* node, std::string_view name) { return xml::is(node, name); }
  static std::string name(const xmlNode* node) { return std::string(xml::name(node)); }
  static int line(const xmlNode* node) { return xml::line(node); }
  static std::vector<const xmlNode*> elements(const xmlNode* parent) { return xml::elements(parent); }
  static std::optional<std::string> attribute(const xmlNode* node, const char* name) {
    return xml::attribute(node, name);
  }

  void allowOnly(const xmlNode* node, std::initializer_list<std::string_view> allowed) const {
    reader_.allowOnly(node, allowed);
  }
  // A required text attribute; an error when missing or empty.
  std::string required(const xmlNode* node, const char* attr) const { return reader_.required(node, attr); }
  // A finite number in [lo, hi]; `fallback` when the attribute is absent (nullopt: required), and after an
  // error (then `lo` without a fallback).
  double number(const xmlNode* node, const char* attr, std::optional<double> fallback, double lo,
                double hi) const;
  // "true"/"false".
  bool flag(const xmlNode* node, const char* attr, bool fallback) const {
    return reader_.boolean(node, attr).value_or(fallback);
  }

 private:
  std::vector<Diagnostic>* out_;
  xml::Reader reader_;
};

}  // namespace roost::strategy::detail
