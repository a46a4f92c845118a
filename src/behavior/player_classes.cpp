#include "roost/behavior/player_classes.hpp"

#include <libxml/tree.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "roost/xml/document.hpp"
#include "roost/xml/node.hpp"

namespace roost::behavior {
namespace {

using xml::attribute;
using xml::is;

const xmlNode* findElement(const xmlNode* n, const char* name) {
  for (; n != nullptr; n = n->next) {
    if (is(n, name)) return n;
    if (n->type == XML_ELEMENT_NODE) {
      if (const xmlNode* found = findElement(n->children, name)) return found;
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
  PlayerClassesResult result;
  auto fail = [&](int line, std::string message) {
    result.diagnostics.push_back({sourceName, line, std::move(message), false});
  };
  const auto doc = xml::parse(xml, sourceName, xml::collectInto(result.diagnostics));
  if (!doc) return result;
  const xmlNode* top = findElement(doc->root(), "player-classes");
  if (top == nullptr) {
    fail(0, "no <player-classes> element");
    return result;
  }
  PlayerClasses classes;
  classes.defaultClass = attribute(top, "default").value_or("");
  std::set<int> taken;
  for (const xmlNode* c = top->children; c != nullptr; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    const int line = xml::line(c);
    if (!is(c, "class")) {
      fail(line, "unexpected <" + std::string(xml::name(c)) + "> in <player-classes>, expected <class>");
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
    fail(xml::line(top), "default class '" + classes.defaultClass + "' is not defined");
  }
  if (!hasErrors(result.diagnostics)) result.classes = std::move(classes);
  return result;
}

PlayerClassesResult loadPlayerClasses(const std::string& path) {
  PlayerClassesResult result;
  const auto text = xml::readFile(path, xml::collectInto(result.diagnostics));
  if (!text) return result;
  return parsePlayerClasses(*text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace roost::behavior
