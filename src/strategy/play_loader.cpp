// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "roost/strategy/play_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "xml_reader.hpp"

namespace roost::strategy {
namespace {

using detail::XmlReader;

bool validName(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

class PlayReader {
 public:
  PlayReader(XmlReader& r, const PlayLoadOptions& options) : r_(r), options_(options) {}

  std::optional<Play> read(const xmlNode* top) {
    Play play;
    play.file = r_.file();
    r_.allowOnly(top, {"name", "attribute", "applicable", "abort", "score", "timeout"});
    play.name = r_.required(top, "name");
    if (!play.name.empty() && !validName(play.name))
      r_.error(top, "<play>: name '" + play.name + "' is not [A-Za-z_][A-Za-z0-9_.-]*");
    const std::string attribute = r_.required(top, "attribute");
    if (auto a = gameStateFromName(attribute))
      play.attribute = *a;
    else if (!attribute.empty())
      r_.error(top, "<play>: attribute must be attack, stalemate or defense, got \"" + attribute + "\"");
    play.applicable = condition(top, "applicable");
    if (XmlReader::attribute(top, "abort")) play.abort = condition(top, "abort");
    play.score = r_.number(top, "score", 1, -1e6, 1e6);
    play.timeout = r_.number(top, "timeout", 30, 0.02, 3600);
    for (const xmlNode* e : XmlReader::elements(top)) {
      if (!XmlReader::is(e, "state")) {
        r_.error(e, "unexpected <" + XmlReader::name(e) + "> in <play>, expected <state>");
        continue;
      }
      play.states.push_back(state(e));
    }
    if (play.states.empty()) r_.error(top, "<play> '" + play.name + "' has no <state>");
    // Names and switch targets, now that every state is known.
    std::map<std::string, int> seen;
    for (const PlayState& s : play.states) {
      if (!seen.emplace(s.name, s.line).second)
        r_.errorAt(s.line, "state '" + s.name + "' is defined twice (first at line " +
                               std::to_string(seen[s.name]) + ")");
    }
    for (const PlayState& s : play.states) {
      for (const SwitchRule& rule : s.switches) {
        if (rule.to != "succeed" && rule.to != "fail" && !seen.count(rule.to)) {
          std::string states;
          for (const auto& [name, line] : seen)
            states += (states.empty() ? "" : ", ") + name;
          r_.errorAt(rule.line, "state '" + s.name + "': switch to unknown state '" + rule.to +
                                    "' (states: " + states + "; or succeed, fail)");
        }
      }
    }
    if (r_.failed()) return std::nullopt;
    return play;
  }

 private:
  Condition condition(const xmlNode* node, const char* attr) {
    const auto text = XmlReader::attribute(node, attr);
    if (!text) return {};
    std::string error;
    auto c = Condition::parse(*text, error);
    if (!c) {
      r_.error(node, "<" + XmlReader::name(node) + ">: " + attr + "=\"" + *text + "\": " + error);
      return {};
    }
    return std::move(*c);
  }

  PlayState state(const xmlNode* node) {
    PlayState s;
    s.line = XmlReader::line(node);
    r_.allowOnly(node, {"name"});
    s.name = r_.required(node, "name");
    if (!s.name.empty() && !validName(s.name))
      r_.error(node, "<state>: name '" + s.name + "' is not [A-Za-z_][A-Za-z0-9_.-]*");
    if (s.name == "succeed" || s.name == "fail") r_.error(node, "<state>: '" + s.name + "' is reserved");
    bool haveMatch = false;
    for (const xmlNode* e : XmlReader::elements(node)) {
      if (XmlReader::is(e, "match")) {
        if (haveMatch) r_.error(e, "state '" + s.name + "' has a second <match>");
        haveMatch = true;
        s.match = match(e);
      } else if (XmlReader::is(e, "switch")) {
        SwitchRule rule;
        rule.line = XmlReader::line(e);
        r_.allowOnly(e, {"to", "when", "after"});
        rule.to = r_.required(e, "to");
        rule.when = condition(e, "when");
        rule.after = r_.number(e, "after", 0, 0, 3600);
        s.switches.push_back(std::move(rule));
      } else {
        r_.error(e, "unexpected <" + XmlReader::name(e) + "> in <state>, expected <match> or <switch>");
      }
    }
    if (!haveMatch) r_.error(node, "state '" + s.name + "' has no <match>");
    return s;
  }

  RoleMatchItem match(const xmlNode* node) {
    RoleMatchItem item;
    r_.allowOnly(node, {"mode"});
    const std::string mode = XmlReader::attribute(node, "mode").value_or("always");
    if (mode == "none")
      item.mode = MatchMode::kNoMatch;
    else if (mode == "once")
      item.mode = MatchMode::kMatchOnce;
    else if (mode == "always")
      item.mode = MatchMode::kMatchAlways;
    else
      r_.error(node, "<match>: mode must be none, once or always, got \"" + mode + "\"");
    std::set<std::string, std::less<>> names;
    for (const xmlNode* e : XmlReader::elements(node)) {
      if (XmlReader::is(e, "goalie")) {
        item.goalie = role(e, "goalie", names);
      } else if (XmlReader::is(e, "group")) {
        RoleGroup g;
        r_.allowOnly(e, {"priority"});
        g.priority = static_cast<int>(r_.number(e, "priority", 1, 0, 100));
        for (const xmlNode* c : XmlReader::elements(e)) {
          if (!XmlReader::is(c, "role")) {
            r_.error(c, "unexpected <" + XmlReader::name(c) + "> in <group>, expected <role>");
            continue;
          }
          g.roles.push_back(role(c, "", names));
        }
        if (g.roles.empty()) r_.error(e, "<group> has no <role>");
        item.groups.push_back(std::move(g));
      } else {
        r_.error(e, "unexpected <" + XmlReader::name(e) + "> in <match>, expected <group> or <goalie>");
      }
    }
    std::stable_sort(item.groups.begin(), item.groups.end(),
                     [](const RoleGroup& a, const RoleGroup& b) { return a.priority < b.priority; });
    return item;
  }

  RoleSpec role(const xmlNode* node, const char* fixedName, std::set<std::string, std::less<>>& names) {
    RoleSpec spec;
    spec.line = XmlReader::line(node);
    r_.allowOnly(node, {"name", "task", "x", "y", "relative", "min-x", "max-x", "min-y", "max-y"});
    spec.name = *fixedName ? std::string(fixedName) : r_.required(node, "name");
    if (!*fixedName && !spec.name.empty() && !validName(spec.name))
      r_.error(node, "<role>: name '" + spec.name + "' is not [A-Za-z_][A-Za-z0-9_.-]*");
    if (!*fixedName && spec.name == "goalie") r_.error(node, "<role>: 'goalie' is the <goalie>'s name");
    if (!spec.name.empty() && !names.insert(spec.name).second)
      r_.error(node, "role '" + spec.name + "' appears twice in the state");
    spec.task =
        *fixedName ? XmlReader::attribute(node, "task").value_or("keeper") : r_.required(node, "task");
    if (!spec.task.empty() && !options_.tasks.empty() && !options_.tasks.count(spec.task)) {
      std::string known;
      for (const auto& t : options_.tasks)
        known += (known.empty() ? "" : ", ") + t;
      r_.error(node, "role '" + spec.name + "': unknown task '" + spec.task + "' (tasks: " + known + ")");
    }
    const std::string relative = XmlReader::attribute(node, "relative").value_or("field");
    if (relative == "field")
      spec.target.relative = Target::Relative::kField;
    else if (relative == "ball")
      spec.target.relative = Target::Relative::kBall;
    else if (relative == "ball-x")
      spec.target.relative = Target::Relative::kBallX;
    else
      r_.error(node, "<" + XmlReader::name(node) + ">: relative must be field, ball or ball-x, got \"" +
                         relative + "\"");
    spec.target.offset.x() =
        r_.number(node, "x", *fixedName ? std::optional<double>(-14.0) : std::nullopt, -30, 30);
    spec.target.offset.y() =
        r_.number(node, "y", *fixedName ? std::optional<double>(0.0) : std::nullopt, -20, 20);
    spec.target.minX = r_.number(node, "min-x", -15, -15, 15);
    spec.target.maxX = r_.number(node, "max-x", 15, -15, 15);
    spec.target.minY = r_.number(node, "min-y", -10, -10, 10);
    spec.target.maxY = r_.number(node, "max-y", 10, -10, 10);
    if (spec.target.minX > spec.target.maxX || spec.target.minY > spec.target.maxY)
      r_.error(node, "role '" + spec.name + "': min-x/min-y must not exceed max-x/max-y");
    return spec;
  }

  XmlReader& r_;
  const PlayLoadOptions& options_;
};

}  // namespace

PlayResult parsePlay(std::string_view xml, const std::string& sourceName, const PlayLoadOptions& options) {
  PlayResult result;
  XmlReader r(sourceName, result.diagnostics);
  const auto doc = r.parse(xml);
  if (!doc) return result;
  const xmlNode* top = doc->root();
  if (!XmlReader::is(top, "play")) {
    r.error(top, "the document element must be <play>, not <" + XmlReader::name(top) + ">");
    return result;
  }
  PlayReader reader(r, options);
  result.play = reader.read(top);
  return result;
}

PlayResult loadPlayFile(const std::string& path, const PlayLoadOptions& options) {
  PlayResult result;
  const auto text = XmlReader(path, result.diagnostics).readFile();
  if (!text) return result;
  return parsePlay(*text, path, options);
}

PlaysResult loadPlayDirectory(const std::string& dir, const PlayLoadOptions& options) {
  PlaysResult result;
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".xml" && entry.is_regular_file()) files.push_back(entry.path().string());
  }
  if (ec) {
    result.diagnostics.push_back({dir, 0, "cannot list the plays directory: " + ec.message(), false});
    return result;
  }
  std::sort(files.begin(), files.end());
  std::map<std::string, std::string> names;
  std::vector<Play> plays;
  for (const auto& file : files) {
    PlayResult one = loadPlayFile(file, options);
    result.diagnostics.insert(result.diagnostics.end(), one.diagnostics.begin(), one.diagnostics.end());
    if (!one.play) continue;
    if (auto [it, fresh] = names.emplace(one.play->name, file); !fresh) {
      result.diagnostics.push_back(
          {file, 1, "play '" + one.play->name + "' is also defined in " + it->second, false});
      continue;
    }
    plays.push_back(std::move(*one.play));
  }
  if (files.empty()) result.diagnostics.push_back({dir, 0, "no *.xml play files", true});
  if (result.ok()) result.plays = std::move(plays);
  return result;
}

}  // namespace roost::strategy
