#include "roost/server/trainer_command.hpp"

#include <fmt/format.h>

#include <cmath>

#include "roost/sexp/document.hpp"

namespace roost::server {

namespace {

struct Failure {
  std::size_t offset;
  std::string message;
};

std::string quote(const sexp::Expr& e, std::string_view text) {
  // The command's own text, shortened, for the error message.
  std::size_t end = e.offset() + 1;
  int depth = 0;
  for (std::size_t i = e.offset(); i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) {
      end = i + 1;
      break;
    }
  }
  std::string_view s = text.substr(e.offset(), end - e.offset());
  if (s.size() > 60) return std::string(s.substr(0, 57)) + "...";
  return std::string(s);
}

// (NAME X Y Z): three finite numbers.
Eigen::Vector3d vector3(const sexp::Expr& list) {
  if (list.size() != 4) throw Failure{list.offset(), fmt::format("({} ...) needs 3 numbers", list.head())};
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const auto e = list[static_cast<std::size_t>(i) + 1];
    const auto r = e.toDouble();
    if (!r.ok() || !std::isfinite(r.value))
      throw Failure{e.offset(), fmt::format("'{}' is not a finite number", e.text())};
    v[i] = r.value;
  }
  return v;
}

protocol::Side side(const sexp::Expr& e, bool allowNone) {
  const auto t = e.text();
  if (t == "Left" || t == "left") return protocol::Side::kLeft;
  if (t == "Right" || t == "right") return protocol::Side::kRight;
  if (allowNone && (t == "None" || t == "none")) return protocol::Side::kUnknown;
  throw Failure{e.offset(), fmt::format("side '{}' is not Left or Right", e.text())};
}

void requireSize(const sexp::Expr& cmd, std::size_t n) {
  if (cmd.size() != n)
    throw Failure{cmd.offset(),
                  fmt::format("({} ...) takes {} argument{}", cmd.head(), n - 1, n == 2 ? "" : "s")};
}

TrainerCommand parseAgent(const sexp::Expr& cmd) {
  AgentCommand a;
  bool haveUnum = false;
  for (auto it = cmd.first().next(); it; it = it.next()) {
    const auto head = it.head();
    if (!it.isList()) throw Failure{it.offset(), fmt::format("unexpected '{}'", it.text())};
    if (head == "unum") {
      const auto n = it[1].toInt();
      if (it.size() != 2 || !n.ok() || n.value < 1)
        throw Failure{it.offset(), "(unum N) needs a uniform number from 1"};
      a.unum = n.value;
      haveUnum = true;
    } else if (head == "team") {
      if (it.size() != 2) throw Failure{it.offset(), "(team Left|Right)"};
      a.side = side(it[1], false);
    } else if (head == "pos") {
      a.pos = vector3(it);
    } else if (head == "move") {
      if (it.size() != 5) throw Failure{it.offset(), "(move X Y Z ROT) needs 4 numbers"};
      std::array<double, 4> v{};
      for (std::size_t i = 0; i < 4; ++i) {
        const auto r = it[i + 1].toDouble();
        if (!r.ok() || !std::isfinite(r.value))
          throw Failure{it[i + 1].offset(), fmt::format("'{}' is not a finite number", it[i + 1].text())};
        v[i] = r.value;
      }
      a.pos = Eigen::Vector3d(v[0], v[1], v[2]);
      a.yawDeg = v[3];
    } else {
      // rcssserver3d also knows (battery ...), (temperature ...): not simulated here.
      throw Failure{it.offset(), fmt::format("unknown agent field ({} ...)", head)};
    }
  }
  if (!haveUnum || a.side == protocol::Side::kUnknown)
    throw Failure{cmd.offset(), "(agent ...) needs (unum N) and (team Left|Right)"};
  return a;
}

// (select|kill|repos [(unum N) (team T)]).
AgentRef parseAgentRef(const sexp::Expr& cmd) {
  AgentRef r;
  for (auto it = cmd.first().next(); it; it = it.next()) {
    if (!it.isList() || it.size() != 2)
      throw Failure{it.offset(), fmt::format("({} ...) takes (unum N) and (team Left|Right)", cmd.head())};
    if (it.head() == "unum") {
      const auto n = it[1].toInt();
      if (!n.ok() || n.value < 1) throw Failure{it.offset(), "(unum N) needs a uniform number from 1"};
      r.unum = n.value;
    } else if (it.head() == "team") {
      r.side = side(it[1], false);
    } else {
      throw Failure{it.offset(), fmt::format("({} ...) takes (unum N) and (team Left|Right)", cmd.head())};
    }
  }
  if ((r.unum > 0) != (r.side != protocol::Side::kUnknown))
    throw Failure{cmd.offset(),
                  fmt::format("({} ...) needs both (unum N) and (team Left|Right), or neither", cmd.head())};
  return r;
}

double finiteNumber(const sexp::Expr& e) {
  const auto r = e.toDouble();
  if (!r.ok() || !std::isfinite(r.value))
    throw Failure{e.offset(), fmt::format("'{}' is not a finite number", e.text())};
  return r.value;
}

int score(const sexp::Expr& e) {
  const auto n = e.toInt();
  if (!n.ok() || n.value < 0)
    throw Failure{e.offset(), fmt::format("'{}' is not a score (0 or more)", e.text())};
  return n.value;
}

TrainerCommand parseCommand(const sexp::Expr& cmd) {
  if (!cmd.isList() || cmd.size() == 0)
    throw Failure{cmd.offset(), "a command is a list like (playMode PlayOn)"};
  const auto head = cmd.head();
  if (head == "playMode") {
    requireSize(cmd, 2);
    const auto mode = protocol::playModeFromName(cmd[1].text());
    if (!mode) throw Failure{cmd[1].offset(), fmt::format("unknown play mode '{}'", cmd[1].text())};
    return SetPlayModeCommand{*mode};
  }
  if (head == "kickOff") {
    requireSize(cmd, 2);
    return KickOffCommand{side(cmd[1], true)};
  }
  if (head == "dropBall") return DropBallCommand{};
  if (head == "reqfullstate") return RequestFullStateCommand{};
  if (head == "killsim") return KillSimCommand{};
  if (head == "syn") {
    requireSize(cmd, 1);
    return SyncCommand{};
  }
  if (head == "ball") {
    BallCommand b;
    for (auto it = cmd.first().next(); it; it = it.next()) {
      if (it.head() == "pos")
        b.pos = vector3(it);
      else if (it.head() == "vel")
        b.vel = vector3(it);
      else
        throw Failure{it.offset(), "(ball ...) takes (pos X Y Z) and (vel X Y Z)"};
    }
    if (!b.pos && !b.vel) throw Failure{cmd.offset(), "(ball ...) without (pos ...) or (vel ...)"};
    return b;
  }
  if (head == "agent") return parseAgent(cmd);
  if (head == "select") return SelectCommand{parseAgentRef(cmd)};
  if (head == "kill") return KillCommand{parseAgentRef(cmd)};
  if (head == "repos") return ReposCommand{parseAgentRef(cmd)};
  if (head == "time") {
    requireSize(cmd, 2);
    const auto arg = cmd[1];
    double t = 0;
    if (arg.isList()) {
      if (arg.head() != "now" || arg.size() != 2) throw Failure{arg.offset(), "(time T) or (time (now T))"};
      t = finiteNumber(arg[1]);
    } else {
      t = finiteNumber(arg);
    }
    if (t < 0) throw Failure{arg.offset(), "the game time cannot be negative"};
    return TimeCommand{t};
  }
  if (head == "score") {
    ScoreCommand c;
    if (cmd.size() == 3 && !cmd[1].isList() && !cmd[2].isList()) {
      c.left = score(cmd[1]);
      c.right = score(cmd[2]);
      return c;
    }
    for (auto it = cmd.first().next(); it; it = it.next()) {
      if (it.isList() && it.size() == 2 && it.head() == "left") {
        c.left = score(it[1]);
      } else if (it.isList() && it.size() == 2 && it.head() == "right") {
        c.right = score(it[1]);
      } else {
        throw Failure{it.offset(), "(score (left L) (right R)) or (score L R)"};
      }
    }
    if (!c.left && !c.right) throw Failure{cmd.offset(), "(score (left L) (right R)) or (score L R)"};
    return c;
  }
  throw Failure{cmd.offset(), fmt::format("unknown or unsupported trainer command '{}'", head)};
}

}  // namespace

TrainerMessage parseTrainerMessage(std::string_view payload) {
  TrainerMessage message;
  sexp::Document doc;
  if (!doc.parse(payload)) {
    message.errors.push_back(doc.error().describe());
    return message;
  }
  for (const sexp::Expr cmd : doc.root()) {
    try {
      message.commands.push_back(parseCommand(cmd));
    } catch (const Failure& f) {
      message.errors.push_back(fmt::format("byte {}: {}: {}", f.offset, quote(cmd, payload), f.message));
    }
  }
  return message;
}

}  // namespace roost::server
