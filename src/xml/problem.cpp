#include "roost/xml/problem.hpp"

namespace roost::xml {

std::string Problem::str() const {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(warning ? ": warning: " : ": error: ");
  out.append(message);
  return out;
}

Report collectInto(std::vector<Problem>& out) {
  return [out = &out](Problem p) { out->push_back(std::move(p)); };
}

std::string format(const std::vector<Problem>& problems) {
  std::string out;
  for (const Problem& p : problems)
    out.append(p.str()).append("\n");
  return out;
}

bool hasErrors(const std::vector<Problem>& problems) {
  for (const Problem& p : problems) {
    if (!p.warning) return true;
  }
  return false;
}

}  // namespace roost::xml
