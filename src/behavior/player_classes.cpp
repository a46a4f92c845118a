#include "roost/behavior/player_classes.hpp"

#include "read_file.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "xml_errors.hpp"

namespace roost::behavior {
namespace {

std::optional<std::string> attribute(xmlNodePtr n, const char* name) {
  xmlChar* value = xmlGetNoNsProp(n, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return std::nullopt;
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

bool is(xmlNodePtr n, const char* name) {
  return n != nullptr && n->type == XML_ELEMENT_NODE &&
         std::strcmp(reinterpret_cast<const char*>(n->name), name) == 0;
}

xmlNodePtr findElement(xmlNodePtr n, const char* name) {
  for (; n != nullptr; n = n->next) {
    if (is(n, name)) return n;
    if (n->type == XML_ELEMENT_NODE) {
      if (xmlNodePtr found = findElement(n->children, name)) return found;
    }
  }
  return nullptr;
}

// "1", "2 3 4", "2-5", "1, 6-11": uniform numbers 1..99.
bool parseNumbers(std::string_view text, std::vector<int>& out, std::string& error) {
  std::size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == ',' || text[i] == '\t' || text[i] == '\n'))
      ++i;
  };
  auto number = [&](int& v) {
    auto [ptr, ec] = std::from_chars(text.data() + i, text.data() + text.size(), v);
    if (ec != std::errc() || v < 1 || v > 99) return false;
    i = static_cast<std::size_t>(ptr - text.data());
    return true;
  };
  skip();
  while (i < text.size()) {
    int a = 0;
    if (!number(a)) {
      error = "numbers must be uniform numbers 1-99 or ranges like 2-5, got \"" + std::string(text) + "\"";
      return false;
    }
    int b = a;
    if (i < text.size() && text[i] == '-') {
      ++i;
      if (!number(b) || b < a) {
        error = "bad range in numbers=\"" + std::string(text) + "\"";
        return false;
      }
    }
    for (int v = a; v <= b; ++v)
      out.push_back(v);
    skip();
  }
  if (out.empty()) {
    error = "numbers is empty";
    return false;
  }
  return true;
}

}  // namespace

const PlayerClass* PlayerClasses::byName(std::string_view name) const {
  for (const PlayerClass& c : classes) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const PlayerClass* PlayerClasses::forUniform(int number) const {
  for (const PlayerClass& c : classes) {
    for (int n : c.numbers) {
      if (n == number) return &c;
    }
  }
  return defaultClass.empty() ? nullptr : byName(defaultClass);
}

PlayerClassesResult parsePlayerClasses(std::string_view xml, const std::string& sourceName,
                                       const std::string& baseDir) {
  detail::initXml();
  PlayerClassesResult result;
  auto fail = [&](int line, std::string message) {
    result.diagnostics.push_back({sourceName, line, std::move(message), false});
  };
  xmlDocPtr doc = nullptr;
  {
    detail::XmlErrorCollector collector(sourceName, result.diagnostics);
    doc = xmlReadMemory(xml.data(), static_cast<int>(std::min<std::size_t>(xml.size(), 1u << 30)),
                        sourceName.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
  }
  if (doc == nullptr) {
    if (result.diagnostics.empty()) fail(0, "not well-formed XML");
    return result;
  }
  xmlNodePtr top = findElement(xmlDocGetRootElement(doc), "player-classes");
  if (top == nullptr) {
    fail(0, "no <player-classes> element");
    xmlFreeDoc(doc);
    return result;
  }
  PlayerClasses classes;
  classes.defaultClass = attribute(top, "default").value_or("");
  std::set<int> taken;
  for (xmlNodePtr c = top->children; c != nullptr; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    const int line = static_cast<int>(xmlGetLineNo(c));
    if (!is(c, "class")) {
      fail(line, std::string("unexpected <") + reinterpret_cast<const char*>(c->name) +
                     "> in <player-classes>, expected <class>");
      continue;
    }
    PlayerClass pc;
    pc.line = line;
    pc.name = attribute(c, "name").value_or("");
    const std::string tree = attribute(c, "tree").value_or("");
    pc.root = attribute(c, "root").value_or("");
    if (pc.name.empty()) fail(line, "<class> needs a name");
    if (tree.empty()) fail(line, "class '" + pc.name + "' needs a tree file (tree=\"...\")");
    if (classes.byName(pc.name) != nullptr) fail(line, "class '" + pc.name + "' is defined twice");
    std::filesystem::path path(tree);
    if (!tree.empty() && path.is_relative() && !baseDir.empty()) path = std::filesystem::path(baseDir) / path;
    pc.tree = path.lexically_normal().string();
    if (auto numbers = attribute(c, "numbers")) {
      std::string problem;
      if (!parseNumbers(*numbers, pc.numbers, problem)) fail(line, "class '" + pc.name + "': " + problem);
      for (int n : pc.numbers) {
        if (!taken.insert(n).second) fail(line, "uniform number " + std::to_string(n) + " is in two classes");
      }
    }
    classes.classes.push_back(std::move(pc));
  }
  if (!classes.defaultClass.empty() && classes.byName(classes.defaultClass) == nullptr) {
    fail(static_cast<int>(xmlGetLineNo(top)), "default class '" + classes.defaultClass + "' is not defined");
  }
  xmlFreeDoc(doc);
  if (!hasErrors(result.diagnostics)) result.classes = std::move(classes);
  return result;
}

PlayerClassesResult loadPlayerClasses(const std::string& path) {
  PlayerClassesResult result;
  const auto text = detail::readWholeFile(path, result.diagnostics);
  if (!text) return result;
  return parsePlayerClasses(*text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace roost::behavior
