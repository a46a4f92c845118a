#include "roost/motion/motion_error.hpp"

namespace roost::motion {

// Out of line: GCC 12 at -O3 reports a false -Wrestrict on the inlined string concatenation.
std::string MotionFileError::format(const std::string& file, int line, const std::string& what, int column) {
  std::string out = file;
  out += ':';
  out += std::to_string(line);
  if (column > 0) {
    out += ':';
    out += std::to_string(column);
  }
  out += ": ";
  out += what;
  return out;
}

}  // namespace roost::motion
