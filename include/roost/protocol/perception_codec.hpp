#pragma once
// Server -> agent messages: parsing into a Perception, and writing a Perception in rcssserver3d's format.
//
// Policy for bad content: a structural S-expression error (unbalanced parentheses, stray bytes, nesting
// too deep, an empty message) rejects the whole message. Anything else is local: an unknown perceptor, or
// an unknown object inside See, is skipped with a warning; a malformed perceptor (wrong arity, a number
// that does not parse, NaN/inf, out of range, an unknown joint or foot name) is dropped with a warning and
// the rest of the message is kept. Inside See the unit dropped is one seen object (a player with a
// malformed part is dropped whole; a part with an unknown name is skipped with a warning), not the whole
// See. Perceptors may come in any order; a repeated perceptor overwrites the earlier one (hear messages
// accumulate; FRP is kept once per foot name).
// A message cut short is rejected (unbalanced parentheses) unless it ends exactly between perceptors; then it
// decodes to the perceptors it holds, as any message that carries only some perceptors does.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/protocol/diagnostics.hpp"
#include "roost/protocol/perception.hpp"
#include "roost/sexp/document.hpp"

namespace roost::protocol {

// Keeps a sexp::Document so that parsing a stream of messages reuses its node arena. Parsing into the same
// Perception every cycle allocates nothing once warmed up (hear messages and warnings longer than the
// small-string buffer excepted).
class PerceptionParser {
 public:
  PerceptionParser() = default;
  explicit PerceptionParser(sexp::Limits limits) : doc_(limits) {}

  // Replaces out with the contents of message. Returns false if the message was rejected (out is then
  // empty and report().error says why); warnings are in report() either way.
  bool parse(std::string_view message, Perception& out);
  const ParseReport& report() const { return report_; }

 private:
  sexp::Document doc_;
  ParseReport report_;
  // The vectors of the previous message's vision (moved out of the Perception passed in) and seen players
  // with their part vectors, reused so that a warmed parser fed the same Perception allocates nothing.
  Vision spareVision_;
  std::vector<SeenPlayer> playerPool_;
  // The joint of the k-th HJ of the previous message (index of robot::kJoints): the servers send the joints
  // in the same order every cycle, so one name comparison finds the joint instead of a search of the table.
  std::array<std::uint8_t, robot::kMaxJointCount> jointOrder_{};
};

// One-shot form of PerceptionParser::parse.
ParseReport parsePerception(std::string_view message, Perception& out);

// Appends p in rcssserver3d 0.7.3's order and format, numbers with 2 decimals:
//   (time (now T))(GS (unum N) (team S) (sl L) (sr R) (t T) (pm MODE))(hear ...)...(GYR (n torso) (rt X Y Z))
//   (ACC (n torso) (a X Y Z))(HJ (n hj1) (ax A))(HJ (n hj2) (ax A))(See ...)
//   (HJ raj1..raj4)(HJ laj1..laj4)(HJ rlj1..rlj5)(FRP rf)(HJ rlj6)[(HJ rlj7)(FRP rf1)]
//   (HJ llj1..llj5)(FRP lf)(HJ llj6)[(HJ llj7)(FRP lf1)]
// Inside See: landmarks in their stored order, B, players (team, id, parts), lines, then mypos, myorien,
// ballpos. Absent perceptors are left out. The toe joints' and toe FRPs' places are a guess (no
// recording of robot type 4). Returns an error (and appends nothing) for a non-finite number or a name
// or hear message that cannot be written as an atom.
std::optional<std::string> writePerception(const Perception& p, std::string& out);

}  // namespace roost::protocol
