#include <cmath>

#include "read_helpers.hpp"
#include "roost/protocol/action_codec.hpp"
#include "roost/sexp/writer.hpp"

namespace roost::protocol {
namespace {

using namespace detail;

constexpr std::size_t kMaxSayLength = 20;

class Reader {
 public:
  Reader(Action& out, ParseReport& report) : out_(out), report_(report) {}

  void effector(Expr e) {
    if (!e.isList() || e.head().empty()) {
      warn(issueAt(e, "top-level element is not an (effector ...) list; skipped"));
      return;
    }
    const std::string_view h = e.head();
    Problem p;
    if (const auto id = robot::jointByEffector(h)) {
      double v = 0;
      p = readNumbers(e, h, &v, 1);
      if (!p) out_.jointVelocities[robot::index(*id)] = v;
    } else if (h == "syn") {
      p = checkArity(e, 1, "syn");
      if (!p) out_.syn = true;
    } else if (h == "beam") {
      double v[3]{};
      p = readNumbers(e, "beam", v, 3);
      if (!p) out_.beam = BeamRequest{v[0], v[1], v[2]};
    } else if (h == "say") {
      p = say(e);
    } else if (h == "scene") {
      p = scene(e);
    } else if (h == "init") {
      p = init(e);
    } else {
      warn(issueAt(e, "unknown effector " + quoted(h) + " skipped"));
      return;
    }
    if (p) {
      p->message += "; effector dropped";
      warn(std::move(*p));
    }
  }

 private:
  void warn(Issue i) { report_.warnings.push_back(std::move(i)); }

  Problem say(Expr e) {
    if (auto p = checkArity(e, 2, "say")) return p;
    const Expr m = e[1];
    if (!m.isAtom()) return issueAt(m, "say: the message must be an atom");
    if (auto why = sayMessageError(m.text())) return issueAt(m, std::string("say: ").append(*why));
    out_.say = std::string(m.text());
    return {};
  }

  Problem scene(Expr e) {
    if (e.size() != 2 && e.size() != 3)
      return issueAt(e, "scene: expected (scene PATH) or (scene PATH TYPE)");
    const Expr path = e[1];
    if (path.isList()) return issueAt(path, "scene: the path must be an atom");
    SceneRequest s;
    s.path = path.unescaped();
    if (e.size() == 3) {
      int type = 0;
      if (auto p = readInt(e[2], "scene type", type)) return p;
      if (type < 0 || type > 4)
        return issueAt(e[2], "scene: robot type " + std::to_string(type) + " not in 0-4");
      s.robotType = type;
    }
    out_.scene = std::move(s);
    return {};
  }

  Problem init(Expr e) {
    InitRequest r;
    for (Expr c = e.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, "init")) return p;
      if (c.head() == "unum") {
        if (auto p = checkArity(c, 2, "init (unum)")) return p;
        if (auto p = readInt(c[1], "init (unum)", r.unum)) return p;
        if (r.unum < 0) return issueAt(c[1], "init: negative unum");
      } else if (c.head() == "teamname") {
        if (auto p = checkArity(c, 2, "init (teamname)")) return p;
        if (c[1].isList()) return issueAt(c[1], "init: the team name must be an atom");
        r.teamName = c[1].unescaped();
      } else {
        return issueAt(c, "init: unknown element " + quoted(c.head()));
      }
    }
    out_.init = std::move(r);
    return {};
  }

  Action& out_;
  ParseReport& report_;
};

}  // namespace

std::optional<std::string> sayMessageError(std::string_view msg) {
  if (msg.empty()) return "empty message";
  if (msg.size() > kMaxSayLength) {
    return "message of " + std::to_string(msg.size()) + " characters, at most " +
           std::to_string(kMaxSayLength);
  }
  for (std::size_t i = 0; i < msg.size(); ++i) {
    const auto c = static_cast<unsigned char>(msg[i]);
    if (c < 0x21 || c > 0x7E || c == '(' || c == ')' || c == '"') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02X", c);
      return "character " + std::string(buf) + " at position " + std::to_string(i) +
             " not allowed (printable ASCII without space, parentheses and '\"')";
    }
  }
  return std::nullopt;
}

bool ActionParser::parse(std::string_view message, Action& out) {
  report_.clear();
  out = Action{};
  if (!doc_.parse(message)) {
    report_.error = Issue{doc_.error().offset, doc_.error().message};
    return false;
  }
  Reader reader(out, report_);
  for (const Expr e : doc_.root())
    reader.effector(e);
  return true;
}

ParseReport parseAction(std::string_view message, Action& out) {
  ActionParser parser;
  parser.parse(message, out);
  return parser.report();
}

std::optional<std::string> writeAction(const Action& a, std::string& out) {
  if (a.say) {
    if (auto why = sayMessageError(*a.say)) return std::string("say: ").append(*why);
  }
  if (a.scene && !sexp::isPlainAtom(a.scene->path))
    return "scene: path '" + a.scene->path + "' is not a plain atom";
  if (a.init && !sexp::isPlainAtom(a.init->teamName)) {
    return "init: team name '" + a.init->teamName + "' is not a plain atom";
  }
  if (a.beam && !(std::isfinite(a.beam->x) && std::isfinite(a.beam->y) && std::isfinite(a.beam->rotDeg))) {
    return "beam: non-finite value";
  }
  for (std::size_t i = 0; i < a.jointVelocities.size(); ++i) {
    if (a.jointVelocities[i] && !std::isfinite(*a.jointVelocities[i])) {
      return std::string(robot::kJoints[i].effector) + ": non-finite velocity";
    }
  }

  sexp::Writer w(out, sexp::Spacing::kCompact);
  if (a.scene) {
    w.open("scene").atom(a.scene->path);
    if (a.scene->robotType) w.integer(*a.scene->robotType);
    w.close();
  }
  if (a.init)
    w.open("init")
        .open("unum")
        .integer(a.init->unum)
        .close()
        .open("teamname")
        .atom(a.init->teamName)
        .close()
        .close();
  if (a.beam) w.open("beam").shortest(a.beam->x).shortest(a.beam->y).shortest(a.beam->rotDeg).close();
  for (std::size_t i = 0; i < a.jointVelocities.size(); ++i) {
    if (a.jointVelocities[i]) w.open(robot::kJoints[i].effector).shortest(*a.jointVelocities[i]).close();
  }
  if (a.say) w.open("say").atom(*a.say).close();
  if (a.syn) w.open("syn").close();
  return std::nullopt;
}

}  // namespace roost::protocol
