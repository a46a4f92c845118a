#pragma once
// Agent -> server messages: writing an Action as agents do, and parsing one as the server must.
//
// Written order: (scene PATH [TYPE]) (init (unum N)(teamname T)) (beam X Y ROT) the joint velocities in
// JointId order (he1 he2 lae1-4 rae1-4 lle1-6 rle1-6 [lle7 rle7]) (say MSG) (syn), without spaces between
// them, numbers in the shortest form that parses back to the same double ("-14", "4.93203e-08").
//
// Parsing: effectors in any order. An unknown effector is skipped with a warning; a malformed one (wrong
// arity, a bad number, NaN, an invalid say message) is dropped with a warning and the rest kept; a
// structural S-expression error rejects the message.

#include <optional>
#include <string>
#include <string_view>

#include "roost/protocol/action.hpp"
#include "roost/protocol/diagnostics.hpp"
#include "roost/sexp/document.hpp"

namespace roost::protocol {

// nullopt if msg may be said: 1 to 20 characters, each printable ASCII 0x21-0x7E other than '(' and ')'
// (the protocol's rule: 0x20-0x7E without space and parentheses) and other than '"', which rcssserver3d's
// parser would read as the start of a quoted string. Otherwise the reason.
std::optional<std::string> sayMessageError(std::string_view msg);

class ActionParser {
 public:
  ActionParser() = default;
  explicit ActionParser(sexp::Limits limits) : doc_(limits) {}

  // Replaces out with the contents of message; false if the message was rejected (see report()).
  bool parse(std::string_view message, Action& out);
  const ParseReport& report() const { return report_; }

 private:
  sexp::Document doc_;
  ParseReport report_;
};

ParseReport parseAction(std::string_view message, Action& out);

// Appends the action. Returns an error (and appends nothing) for a non-finite number, an invalid say
// message, or a scene path or team name that cannot be written as an atom.
std::optional<std::string> writeAction(const Action& a, std::string& out);

}  // namespace roost::protocol
