// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "xml_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

#include "../behavior/read_file.hpp"
#include "../behavior/xml_errors.hpp"

namespace roost::strategy::detail {
namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

XmlDocument XmlReader::parse(std::string_view text) {
  behavior::detail::initXml();
  xmlDocPtr doc = nullptr;
  const std::size_t before = out_->size();
  {
    behavior::detail::XmlErrorCollector collector(file_, *out_);
    doc = xmlReadMemory(text.data(), static_cast<int>(std::min<std::size_t>(text.size(), 1u << 30)),
                        file_.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
  }
  if (doc == nullptr && out_->size() == before) out_->push_back({file_, 0, "not well-formed XML", false});
  return XmlDocument(doc);
}

XmlDocument XmlReader::load() {
  const auto text = behavior::detail::readWholeFile(file_, *out_);
  if (!text) return nullptr;
  return parse(*text);
}

void XmlReader::error(xmlNodePtr node, const std::string& message) {
  out_->push_back({file_, line(node), message, false});
}

void XmlReader::warning(xmlNodePtr node, const std::string& message) {
  out_->push_back({file_, line(node), message, true});
}

bool XmlReader::is(xmlNodePtr node, const char* name) {
  return node != nullptr && node->type == XML_ELEMENT_NODE &&
         std::strcmp(reinterpret_cast<const char*>(node->name), name) == 0;
}

std::string XmlReader::name(xmlNodePtr node) {
  return node != nullptr ? reinterpret_cast<const char*>(node->name) : "";
}

int XmlReader::line(xmlNodePtr node) {
  return node != nullptr ? static_cast<int>(xmlGetLineNo(node)) : 0;
}

std::vector<xmlNodePtr> XmlReader::elements(xmlNodePtr parent) {
  std::vector<xmlNodePtr> out;
  if (parent == nullptr) return out;
  for (xmlNodePtr c = parent->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  }
  return out;
}

std::optional<std::string> XmlReader::attribute(xmlNodePtr node, const char* name) {
  xmlChar* value = xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return std::nullopt;
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

void XmlReader::allowOnly(xmlNodePtr node, std::initializer_list<std::string_view> allowed) {
  for (xmlAttrPtr a = node->properties; a != nullptr; a = a->next) {
    const std::string_view attr = reinterpret_cast<const char*>(a->name);
    bool ok = false;
    for (auto name : allowed)
      ok = ok || name == attr;
    if (ok) continue;
    std::string list;
    for (auto name : allowed)
      list += (list.empty() ? "" : ", ") + std::string(name);
    error(node, "<" + name(node) + ">: unknown attribute '" + std::string(attr) +
                    "' (allowed: " + (list.empty() ? "none" : list) + ")");
  }
}

std::string XmlReader::required(xmlNodePtr node, const char* attr) {
  auto v = attribute(node, attr);
  if (!v || v->empty()) {
    error(node, "<" + name(node) + "> needs " + attr + "=\"...\"");
    return {};
  }
  return *v;
}

double XmlReader::number(xmlNodePtr node, const char* attr, std::optional<double> fallback, double lo,
                         double hi) {
  const auto text = attribute(node, attr);
  if (!text) {
    if (!fallback) error(node, "<" + name(node) + "> needs " + attr + "=\"NUMBER\"");
    return fallback.value_or(lo);
  }
  double v = 0;
  std::string_view s = *text;
  while (!s.empty() && s.front() == ' ')
    s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
    error(node, "<" + name(node) + ">: " + attr + " expects a finite number, got \"" + *text + "\"");
    return fallback.value_or(lo);
  }
  if (v < lo || v > hi) {
    error(node, "<" + name(node) + ">: " + attr + " = " + *text + " is out of range [" + formatNumber(lo) +
                    ", " + formatNumber(hi) + "]");
    return fallback.value_or(lo);
  }
  return v;
}

bool XmlReader::flag(xmlNodePtr node, const char* attr, bool fallback) {
  const auto text = attribute(node, attr);
  if (!text) return fallback;
  if (*text == "true") return true;
  if (*text == "false") return false;
  error(node, "<" + name(node) + ">: " + attr + " expects true or false, got \"" + *text + "\"");
  return fallback;
}

}  // namespace roost::strategy::detail
