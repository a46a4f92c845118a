#pragma once
// roost-agent --decode: server messages one per line in, one JSON object per line out.

#include <cstddef>
#include <istream>
#include <ostream>

namespace roost::protocol {

// Reads messages from in (one per line; a trailing CR is ignored, empty lines are skipped), writes each
// as perceptionToJson to out. A line that is rejected gets "LINE:OFFSET: error: MESSAGE" on err (line
// numbers from 1, offset in bytes from the line start) and is skipped; skipped parts of an accepted line
// get "LINE:OFFSET: warning: MESSAGE". Returns the number of rejected lines.
std::size_t decodeMessages(std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace roost::protocol
