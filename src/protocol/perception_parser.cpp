#include <array>

#include "read_helpers.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/robot/joints.hpp"

namespace roost::protocol {
namespace {

using namespace detail;

Problem readPolarList(Expr list, std::string_view context, Polar& out) {
  if (!list.isList() || list.head() != "pol")
    return issueAt(list, std::string(context) + ": expected (pol D H V)");
  double v[3]{};
  if (auto p = readNumbers(list, context, v, 3)) return p;
  out = Polar{v[0], v[1], v[2]};
  return {};
}

// (NAME (pol D H V)) as used by landmarks and the ball.
Problem readSingleton(Expr obj, Polar& out) {
  const std::string_view context = obj.head();
  if (auto p = checkArity(obj, 2, context)) return p;
  return readPolarList(obj[1], context, out);
}

std::optional<Landmark> landmarkByName(std::string_view name) {
  for (std::size_t i = 0; i < kLandmarkNames.size(); ++i) {
    if (kLandmarkNames[i] == name) return static_cast<Landmark>(i);
  }
  return std::nullopt;
}

std::optional<PlayerPart> partByName(std::string_view name) {
  for (std::size_t i = 0; i < kPlayerPartNames.size(); ++i) {
    if (kPlayerPartNames[i] == name) return static_cast<PlayerPart>(i);
  }
  return std::nullopt;
}

class Reader {
 public:
  using JointOrder = std::array<std::uint8_t, robot::kMaxJointCount>;
  Reader(Perception& out, ParseReport& report, Vision& spareVision, std::vector<SeenPlayer>& playerPool,
         JointOrder& jointOrder)
      : out_(out),
        report_(report),
        spareVision_(spareVision),
        playerPool_(playerPool),
        jointOrder_(jointOrder) {}

  void perceptor(Expr e) {
    if (!e.isList() || e.head().empty()) {
      warn(issueAt(e, "top-level element is not a (perceptor ...) list; skipped"));
      return;
    }
    const std::string_view h = e.head();
    Problem p;
    if (h == "HJ") {
      p = hingeJoint(e);
    } else if (h == "See") {
      p = see(e);
    } else if (h == "time") {
      p = time(e);
    } else if (h == "GS") {
      p = gameState(e);
    } else if (h == "GYR") {
      p = torsoVector(e, {"GYR", "GYR (n)", "rt", "GYR (rt)"}, out_.gyroDegPerSec);
    } else if (h == "ACC") {
      p = torsoVector(e, {"ACC", "ACC (n)", "a", "ACC (a)"}, out_.acceleration);
    } else if (h == "FRP") {
      p = forceResistance(e);
    } else if (h == "hear") {
      p = hear(e);
    } else {
      warn(issueAt(e, "unknown perceptor " + quoted(h) + " skipped"));
      return;
    }
    if (p) {
      p->message += "; perceptor dropped";
      warn(std::move(*p));
    }
  }

 private:
  void warn(Issue i) { report_.warnings.push_back(std::move(i)); }

  Problem time(Expr e) {
    if (auto p = checkArity(e, 2, "time")) return p;
    const Expr now = e[1];
    if (now.head() != "now") return issueAt(now, "time: expected (now T)");
    double t = 0;
    if (auto p = readNumbers(now, "time (now)", &t, 1)) return p;
    out_.time = t;
    return {};
  }

  Problem hingeJoint(Expr e) {
    std::string_view name;
    std::optional<double> angle;
    Expr nameAt;
    for (Expr c = e.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, "HJ")) return p;
      const std::string_view h = c.head();
      if (h == "n") {
        if (auto p = readName(c, "HJ (n)", name)) return p;
        nameAt = c[1];
      } else if (h == "ax") {
        double v = 0;
        if (auto p = readNumbers(c, "HJ (ax)", &v, 1)) return p;
        angle = v;
      } else {
        return issueAt(c, "HJ: unknown element " + quoted(h));
      }
    }
    if (!nameAt) return issueAt(e, "HJ: missing (n NAME)");
    if (!angle) return issueAt(e, "HJ: missing (ax ANGLE)");
    // The joint in this place of the previous message, else a search (and the place remembered).
    std::optional<robot::JointId> id;
    const std::size_t place = hingeJoints_++;
    if (place < jointOrder_.size() && robot::kJoints[jointOrder_[place]].perceptor == name) {
      id = robot::kJoints[jointOrder_[place]].id;
    } else {
      id = robot::jointByPerceptor(name);
      if (id && place < jointOrder_.size()) jointOrder_[place] = static_cast<std::uint8_t>(robot::index(*id));
    }
    if (!id) return issueAt(nameAt, "HJ: unknown joint " + quoted(name));
    out_.jointAnglesDeg[robot::index(*id)] = *angle;
    return {};
  }

  struct VectorNames {
    std::string_view context, nameContext, key, keyContext;
  };

  Problem torsoVector(Expr e, const VectorNames& names, std::optional<Eigen::Vector3d>& target) {
    const std::string_view context = names.context;
    std::optional<Eigen::Vector3d> value;
    bool named = false;
    for (Expr c = e.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, context)) return p;
      if (c.head() == "n") {
        std::string_view name;
        if (auto p = readName(c, names.nameContext, name)) return p;
        if (name != "torso") {
          return issueAt(c[1], std::string(context) + ": unknown body " + quoted(name) + " (expected torso)");
        }
        named = true;
      } else if (c.head() == names.key) {
        double v[3]{};
        if (auto p = readNumbers(c, names.keyContext, v, 3)) return p;
        value = Eigen::Vector3d(v[0], v[1], v[2]);
      } else {
        return issueAt(c, std::string(context) + ": unknown element " + quoted(c.head()));
      }
    }
    if (!named) return issueAt(e, std::string(context) + ": missing (n torso)");
    if (!value) return issueAt(e, std::string(names.keyContext) + ": missing X Y Z");
    target = *value;
    return {};
  }

  Problem forceResistance(Expr e) {
    ForceResistance f;
    bool hasName = false, hasC = false, hasF = false;
    for (Expr c = e.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, "FRP")) return p;
      const std::string_view h = c.head();
      double v[3]{};
      if (h == "n") {
        std::string_view name;
        if (auto p = readName(c, "FRP (n)", name)) return p;
        if (name != "lf" && name != "rf" && name != "lf1" && name != "rf1") {
          return issueAt(c[1], "FRP: unknown foot " + quoted(name));
        }
        f.name = name;
        hasName = true;
      } else if (h == "c") {
        if (auto p = readNumbers(c, "FRP (c)", v, 3)) return p;
        f.center = Eigen::Vector3d(v[0], v[1], v[2]);
        hasC = true;
      } else if (h == "f") {
        if (auto p = readNumbers(c, "FRP (f)", v, 3)) return p;
        f.force = Eigen::Vector3d(v[0], v[1], v[2]);
        hasF = true;
      } else {
        return issueAt(c, "FRP: unknown element " + quoted(h));
      }
    }
    if (!hasName || !hasC || !hasF) return issueAt(e, "FRP: expected (n NAME) (c X Y Z) (f X Y Z)");
    for (auto& existing : out_.forces) {
      if (existing.name == f.name) {
        existing = std::move(f);
        return {};
      }
    }
    out_.forces.push_back(std::move(f));
    return {};
  }

  // (hear TEAM TIME self|DIRECTION MSG), or the older (hear TIME self|DIRECTION MSG) without a team.
  Problem hear(Expr e) {
    if (e.size() != 5 && e.size() != 4) {
      return issueAt(e, "hear: expected (hear TEAM TIME self|DIRECTION MESSAGE), found " +
                            std::to_string(e.size() - 1) + " values");
    }
    HeardMessage m;
    Expr c = e.first().next();
    if (e.size() == 5) {
      if (!c.isAtom()) return issueAt(c, "hear: expected a team name");
      m.team = c.text();
      c = c.next();
    }
    if (auto p = readNumber(c, "hear time", m.time)) return p;
    c = c.next();
    if (c.isAtom() && c.text() == "self") {
      m.self = true;
    } else if (auto p = readNumber(c, "hear direction", m.directionDeg)) {
      return p;
    }
    c = c.next();
    if (c.isList()) return issueAt(c, "hear: the message must be an atom");
    m.message = c.unescaped();
    out_.heard.push_back(std::move(m));
    return {};
  }

  Problem gameState(Expr e) {
    GameState gs;
    for (Expr c = e.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, "GS")) return p;
      const std::string_view h = c.head();
      if (h == "unum") {
        int v = 0;
        if (auto p = checkArity(c, 2, "GS (unum)")) return p;
        if (auto p = readInt(c[1], "GS (unum)", v)) return p;
        gs.unum = v;
      } else if (h == "team") {
        std::string_view side;
        if (auto p = readName(c, "GS (team)", side)) return p;
        if (side == "left") {
          gs.side = Side::kLeft;
        } else if (side == "right") {
          gs.side = Side::kRight;
        } else {
          return issueAt(c[1], "GS (team): expected left or right, found " + quoted(side));
        }
      } else if (h == "sl" || h == "sr") {
        int v = 0;
        const std::string_view context = h == "sl" ? "GS (sl)" : "GS (sr)";
        if (auto p = checkArity(c, 2, context)) return p;
        if (auto p = readInt(c[1], context, v)) return p;
        (h == "sl" ? gs.scoreLeft : gs.scoreRight) = v;
      } else if (h == "t") {
        double t = 0;
        if (auto p = readNumbers(c, "GS (t)", &t, 1)) return p;
        gs.gameTime = t;
      } else if (h == "pm") {
        std::string_view mode;
        if (auto p = readName(c, "GS (pm)", mode)) return p;
        gs.playModeName = mode;
        gs.playMode = playModeFromName(mode);
        if (!gs.playMode) warn(issueAt(c[1], "GS: unknown play mode " + quoted(mode) + " kept by name"));
      } else {
        warn(issueAt(c, "GS: unknown element " + quoted(h) + " skipped"));
      }
    }
    out_.gameState = std::move(gs);
    return {};
  }

  Problem see(Expr e) {
    if (!out_.vision) {
      // Reuse the previous message's vectors (see PerceptionParser::parse).
      out_.vision.emplace(std::move(spareVision_));
      Vision& v = *out_.vision;
      v.landmarks.clear();
      v.ball.reset();
      v.lines.clear();
      for (auto& pl : v.players)
        playerPool_.push_back(std::move(pl));
      v.players.clear();
      v.myPos.reset();
      v.myOrienDeg.reset();
      v.ballPos.reset();
    }
    Vision& v = *out_.vision;
    for (Expr obj = e.first().next(); obj; obj = obj.next()) {
      Problem p = seenObject(obj, v);
      if (p) {
        p->message += "; object dropped";
        warn(std::move(*p));
      }
    }
    return {};
  }

  Problem seenObject(Expr obj, Vision& v) {
    if (auto p = expectTagged(obj, "See")) return p;
    const std::string_view h = obj.head();
    if (h == "P") return player(obj, v);
    if (h == "L") {
      if (auto p = checkArity(obj, 3, "See L")) return p;
      SeenLine line;
      if (auto p = readPolarList(obj[1], "See L", line.begin)) return p;
      if (auto p = readPolarList(obj[2], "See L", line.end)) return p;
      v.lines.push_back(line);
      return {};
    }
    if (h == "B") {
      Polar b;
      if (auto p = readSingleton(obj, b)) return p;
      v.ball = b;
      return {};
    }
    if (const auto id = landmarkByName(h)) {
      Polar pos;
      if (auto p = readSingleton(obj, pos)) return p;
      v.landmarks.push_back({*id, pos});
      return {};
    }
    if (h == "mypos" || h == "ballpos") {
      double x[3]{};
      if (auto p = readNumbers(obj, h, x, 3)) return p;
      (h == "mypos" ? v.myPos : v.ballPos) = Eigen::Vector3d(x[0], x[1], x[2]);
      return {};
    }
    if (h == "myorien") {
      double d = 0;
      if (auto p = readNumbers(obj, "See myorien", &d, 1)) return p;
      v.myOrienDeg = d;
      return {};
    }
    warn(issueAt(obj, "See: unknown object " + quoted(h) + " skipped"));
    return {};
  }

  Problem player(Expr obj, Vision& v) {
    SeenPlayer pl;
    if (!playerPool_.empty()) {
      pl = std::move(playerPool_.back());
      playerPool_.pop_back();
      pl.team.clear();
      pl.parts.clear();
      pl.id = 0;
    }
    Problem p = fillPlayer(obj, pl);
    if (p) {
      playerPool_.push_back(std::move(pl));
      return p;
    }
    v.players.push_back(std::move(pl));
    return {};
  }

  Problem fillPlayer(Expr obj, SeenPlayer& pl) {
    bool hasId = false;
    for (Expr c = obj.first().next(); c; c = c.next()) {
      if (auto p = expectTagged(c, "See P")) return p;
      const std::string_view h = c.head();
      if (h == "team") {
        std::string_view team;
        if (auto p = readName(c, "See P (team)", team)) return p;
        pl.team = team;
      } else if (h == "id") {
        if (auto p = checkArity(c, 2, "See P (id)")) return p;
        if (auto p = readInt(c[1], "See P (id)", pl.id)) return p;
        hasId = true;
      } else if (const auto part = partByName(h)) {
        if (auto p = checkArity(c, 2, h)) return p;
        Polar pos;
        if (auto p = readPolarList(c[1], h, pos)) return p;
        pl.parts.push_back({*part, pos});
      } else {
        warn(issueAt(c, "See P: unknown body part " + quoted(h) + " skipped"));
      }
    }
    if (pl.team.empty()) return issueAt(obj, "See P: missing (team NAME)");
    if (!hasId) return issueAt(obj, "See P: missing (id N)");
    return {};
  }

  Perception& out_;
  ParseReport& report_;
  Vision& spareVision_;
  std::vector<SeenPlayer>& playerPool_;
  JointOrder& jointOrder_;
  std::size_t hingeJoints_ = 0;  // HJ perceptors read so far in this message
};

void reset(Perception& p, Vision& spareVision) {
  p.time.reset();
  p.gameState.reset();
  p.gyroDegPerSec.reset();
  p.acceleration.reset();
  p.jointAnglesDeg.fill(std::nullopt);
  p.forces.clear();
  if (p.vision) spareVision = std::move(*p.vision);
  p.vision.reset();
  p.heard.clear();
}

}  // namespace

bool PerceptionParser::parse(std::string_view message, Perception& out) {
  report_.clear();
  reset(out, spareVision_);
  if (!doc_.parse(message)) {
    report_.error = Issue{doc_.error().offset, doc_.error().message};
    return false;
  }
  Reader reader(out, report_, spareVision_, playerPool_, jointOrder_);
  for (const Expr e : doc_.root())
    reader.perceptor(e);
  return true;
}

ParseReport parsePerception(std::string_view message, Perception& out) {
  PerceptionParser parser;
  parser.parse(message, out);
  return parser.report();
}

}  // namespace roost::protocol
