// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "roost/behavior/trace.hpp"

#include <cstdio>

namespace roost::behavior {
namespace {

char statusLetter(Status s) {
  return s == Status::Running ? 'R' : s == Status::Success ? 'S' : 'F';
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string capabilityText(const TraceEntry& e) {
  if (!e.hasCapability) return {};
  std::string out = "=" + number(e.capability.value);
  if (e.capability.confidence < 1.0) out += "~" + number(e.capability.confidence);
  return out;
}

}  // namespace

void Trace::clear() {
  tick = 0;
  time = 0.0;
  entries.clear();
}

std::string Trace::compact() const {
  char head[64];
  std::snprintf(head, sizeof head, "#%llu t=%.3f ", static_cast<unsigned long long>(tick), time);
  std::string out = head;
  int depth = 0;
  bool first = true;
  for (const TraceEntry& e : entries) {
    for (; depth > e.depth; --depth)
      out += "}";
    if (e.depth > depth) {
      for (; depth < e.depth; ++depth)
        out += "{";
    } else if (!first) {
      out += " ";
    }
    first = false;
    out += e.name;
    if (e.kind != TraceEntry::Kind::Candidate) {
      out += "[";
      out += statusLetter(e.status);
      if (e.committed) out += " C";
      out += "]";
    } else if (e.committed) {
      out += "[C]";
    }
    out += capabilityText(e);
    if (!e.note.empty()) out += " \"" + e.note + "\"";
  }
  for (; depth > 0; --depth)
    out += "}";
  return out;
}

std::string Trace::tree() const {
  std::string out;
  for (const TraceEntry& e : entries) {
    out.append(static_cast<std::size_t>(e.depth) * 2, ' ');
    if (e.kind == TraceEntry::Kind::Node && e.depth > 0) out += "* ";
    if (e.kind == TraceEntry::Kind::Candidate) out += "  ";
    out += e.name;
    if (e.kind != TraceEntry::Kind::Slot) out += "  " + e.what;
    if (e.kind != TraceEntry::Kind::Candidate) out += std::string("  ") + toString(e.status);
    if (e.hasCapability) {
      out += "  capability " + number(e.capability.value);
      if (e.capability.confidence < 1.0) out += " confidence " + number(e.capability.confidence);
    }
    if (e.committed) out += "  COMMITTED";
    if (!e.note.empty()) out += "  -- " + e.note;
    out += "\n";
  }
  return out;
}

std::string Trace::changes() const {
  std::string out;
  for (const TraceEntry& e : entries) {
    if (e.note.empty()) continue;
    if (!out.empty()) out += "; ";
    out += e.name + ": " + e.note;
  }
  return out;
}

}  // namespace roost::behavior
