#pragma once
// Reading the strategy's XML files (conf/strategy.xml, conf/plays/*.xml) with libxml2 and the behavior
// engine's error collector, so that every problem becomes a Diagnostic with file and line like a tree's.

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"

namespace roost::strategy::detail {

using behavior::Diagnostic;

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDocument = std::unique_ptr<xmlDoc, DocFree>;

class XmlReader {
 public:
  XmlReader(std::string file, std::vector<Diagnostic>& out) : file_(std::move(file)), out_(&out) {}

  // Parses the text (no network, no entities); nullptr after reporting why.
  XmlDocument parse(std::string_view text);
  // Reads the file and parses it.
  XmlDocument load();

  const std::string& file() const { return file_; }
  void error(xmlNodePtr node, const std::string& message);
  void warning(xmlNodePtr node, const std::string& message);
  bool failed() const { return behavior::hasErrors(*out_); }

  static bool is(xmlNodePtr node, const char* name);
  static std::string name(xmlNodePtr node);
  static int line(xmlNodePtr node);
  static std::vector<xmlNodePtr> elements(xmlNodePtr parent);
  static std::optional<std::string> attribute(xmlNodePtr node, const char* name);

  // An error for every attribute not in `allowed`, naming the allowed ones.
  void allowOnly(xmlNodePtr node, std::initializer_list<std::string_view> allowed);
  // A required text attribute; an error when missing or empty.
  std::string required(xmlNodePtr node, const char* attr);
  // A finite number in [lo, hi]; `fallback` when the attribute is absent (nullopt: required).
  double number(xmlNodePtr node, const char* attr, std::optional<double> fallback, double lo, double hi);
  // "true"/"false".
  bool flag(xmlNodePtr node, const char* attr, bool fallback);

 private:
  std::string file_;
  std::vector<Diagnostic>* out_;
};

}  // namespace roost::strategy::detail
