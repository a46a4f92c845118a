// Arbitrary bytes as a server message and as an agent message: never crash; whatever is accepted can be
// written back, and what is written back parses again without warnings.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "roost/protocol/action_codec.hpp"
#include "roost/protocol/json.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using namespace roost::protocol;

  Perception p;
  PerceptionParser perceptionParser;
  if (perceptionParser.parse(text, p)) {
    for (const auto& w : perceptionParser.report().warnings)
      check(w.offset < size);
    (void)perceptionToJson(p);
    std::string out;
    // Only a hear message that came as a quoted string with spaces can fail to be written.
    if (!writePerception(p, out) && !out.empty()) {
      Perception back;
      check(perceptionParser.parse(out, back));
      // The one warning that survives a rewrite: a play mode this build does not know.
      const auto& warnings = perceptionParser.report().warnings;
      check(warnings.empty() || (warnings.size() == 1 && back.gameState && !back.gameState->playMode));
      std::string again;
      check(!writePerception(back, again));
      check(again == out);
    }
  } else {
    check(perceptionParser.report().error->offset <= size);
  }

  Action a;
  ActionParser actionParser;
  if (actionParser.parse(text, a)) {
    for (const auto& w : actionParser.report().warnings)
      check(w.offset < size);
    std::string out;
    const auto problem = writeAction(a, out);
    check(!problem || a.scene || a.init);  // only a quoted path or team name can fail
    if (!problem && !out.empty()) {
      Action back;
      check(actionParser.parse(out, back));
      check(actionParser.report().warnings.empty());
      std::string again;
      check(!writeAction(back, again));
      check(again == out);
    }
  } else {
    check(actionParser.report().error->offset <= size);
  }
  return 0;
}
