#include "roost/xml/problem.hpp"

namespace roost::xml {

std::string Problem::str() const {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(warning ? ": warning: " : ": ");
  out.append(message);
  return out;
}

}  // namespace roost::xml
