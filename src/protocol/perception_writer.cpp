#include <cmath>

#include "roost/protocol/perception_codec.hpp"
#include "roost/robot/joints.hpp"
#include "roost/sexp/writer.hpp"

namespace roost::protocol {
namespace {

using robot::JointId;
using sexp::Writer;

class PerceptionWriter {
 public:
  explicit PerceptionWriter(std::string& out) : w_(out, sexp::Spacing::kSpaced) {}

  const std::optional<std::string>& problem() const { return problem_; }

  void write(const Perception& p) {
    if (p.time) w_.open("time").open("now").fixed(check(*p.time, "time")).close().close();
    if (p.gameState) gameState(*p.gameState);
    for (const auto& h : p.heard)
      hear(h);
    if (p.gyroDegPerSec) vector3("GYR", "rt", *p.gyroDegPerSec);
    if (p.acceleration) vector3("ACC", "a", *p.acceleration);
    joint(p, JointId::kHead1);
    joint(p, JointId::kHead2);
    if (p.vision) see(*p.vision);
    for (JointId id : {JointId::kRArm1, JointId::kRArm2, JointId::kRArm3, JointId::kRArm4, JointId::kLArm1,
                       JointId::kLArm2, JointId::kLArm3, JointId::kLArm4}) {
      joint(p, id);
    }
    leg(p, {JointId::kRLeg1, JointId::kRLeg2, JointId::kRLeg3, JointId::kRLeg4, JointId::kRLeg5},
        JointId::kRLeg6, JointId::kRLeg7, "rf", "rf1");
    leg(p, {JointId::kLLeg1, JointId::kLLeg2, JointId::kLLeg3, JointId::kLLeg4, JointId::kLLeg5},
        JointId::kLLeg6, JointId::kLLeg7, "lf", "lf1");
    // Feet with other names are not rcssserver3d's; written last so that nothing is lost.
    for (const auto& f : p.forces) {
      if (f.name != "lf" && f.name != "rf" && f.name != "lf1" && f.name != "rf1") force(f);
    }
  }

 private:
  double check(double v, std::string_view what) {
    if (!std::isfinite(v) && !problem_) problem_ = "non-finite value in " + std::string(what);
    return v;
  }

  void atom(std::string_view text, std::string_view what) {
    if (!sexp::isPlainAtom(text) && !problem_)
      problem_ = std::string(what) + " '" + std::string(text) + "' is not a plain atom";
    w_.atom(text);
  }

  void gameState(const GameState& gs) {
    w_.open("GS");
    if (gs.unum) w_.open("unum").integer(*gs.unum).close();
    if (gs.side != Side::kUnknown) w_.open("team").atom(sideName(gs.side)).close();
    if (gs.scoreLeft) w_.open("sl").integer(*gs.scoreLeft).close();
    if (gs.scoreRight) w_.open("sr").integer(*gs.scoreRight).close();
    if (gs.gameTime) w_.open("t").fixed(check(*gs.gameTime, "GS (t)")).close();
    if (!gs.playModeName.empty()) {
      w_.open("pm");
      atom(gs.playModeName, "play mode");
      w_.close();
    } else if (gs.playMode) {
      w_.open("pm").atom(playModeName(*gs.playMode)).close();
    }
    w_.close();
  }

  void hear(const HeardMessage& h) {
    w_.open("hear");
    if (!h.team.empty()) atom(h.team, "hear team");
    w_.fixed(check(h.time, "hear time"));
    if (h.self) {
      w_.atom("self");
    } else {
      w_.fixed(check(h.directionDeg, "hear direction"));
    }
    atom(h.message, "hear message");
    w_.close();
  }

  void vector3(std::string_view perceptor, std::string_view key, const Eigen::Vector3d& v) {
    w_.open(perceptor).open("n").atom("torso").close().open(key);
    for (int i = 0; i < 3; ++i)
      w_.fixed(check(v[i], perceptor));
    w_.close().close();
  }

  void joint(const Perception& p, JointId id) {
    const auto& angle = p.jointAnglesDeg[robot::index(id)];
    if (!angle) return;
    w_.open("HJ").open("n").atom(robot::joint(id).perceptor).close();
    w_.open("ax").fixed(check(*angle, "HJ")).close().close();
  }

  void leg(const Perception& p, std::initializer_list<JointId> upper, JointId ankleRoll, JointId toe,
           std::string_view foot, std::string_view toeFoot) {
    for (JointId id : upper)
      joint(p, id);
    forceNamed(p, foot);
    joint(p, ankleRoll);
    joint(p, toe);
    forceNamed(p, toeFoot);
  }

  void forceNamed(const Perception& p, std::string_view name) {
    for (const auto& f : p.forces) {
      if (f.name == name) force(f);
    }
  }

  void force(const ForceResistance& f) {
    w_.open("FRP").open("n");
    atom(f.name, "FRP name");
    w_.close().open("c");
    for (int i = 0; i < 3; ++i)
      w_.fixed(check(f.center[i], "FRP (c)"));
    w_.close().open("f");
    for (int i = 0; i < 3; ++i)
      w_.fixed(check(f.force[i], "FRP (f)"));
    w_.close().close();
  }

  void polar(const Polar& p) {
    w_.open("pol")
        .fixed(check(p.distance, "pol"))
        .fixed(check(p.horizontalDeg, "pol"))
        .fixed(check(p.verticalDeg, "pol"))
        .close();
  }

  void see(const Vision& v) {
    w_.open("See");
    for (const auto& l : v.landmarks) {
      w_.open(kLandmarkNames[static_cast<std::size_t>(l.id)]);
      polar(l.pos);
      w_.close();
    }
    if (v.ball) {
      w_.open("B");
      polar(*v.ball);
      w_.close();
    }
    for (const auto& pl : v.players) {
      w_.open("P").open("team");
      atom(pl.team, "player team");
      w_.close().open("id").integer(pl.id).close();
      for (const auto& part : pl.parts) {
        w_.open(kPlayerPartNames[static_cast<std::size_t>(part.part)]);
        polar(part.pos);
        w_.close();
      }
      w_.close();
    }
    for (const auto& l : v.lines) {
      w_.open("L");
      polar(l.begin);
      polar(l.end);
      w_.close();
    }
    if (v.myPos) {
      w_.open("mypos");
      for (int i = 0; i < 3; ++i)
        w_.fixed(check((*v.myPos)[i], "mypos"));
      w_.close();
    }
    if (v.myOrienDeg) w_.open("myorien").fixed(check(*v.myOrienDeg, "myorien")).close();
    if (v.ballPos) {
      w_.open("ballpos");
      for (int i = 0; i < 3; ++i)
        w_.fixed(check((*v.ballPos)[i], "ballpos"));
      w_.close();
    }
    w_.close();
  }

  Writer w_;
  std::optional<std::string> problem_;
};

}  // namespace

std::optional<std::string> writePerception(const Perception& p, std::string& out) {
  const std::size_t before = out.size();
  PerceptionWriter writer(out);
  writer.write(p);
  if (writer.problem()) out.resize(before);
  return writer.problem();
}

}  // namespace roost::protocol
