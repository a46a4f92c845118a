#include "roost/sexp/document.hpp"

#include <array>
#include <cstdio>

namespace roost::sexp {
namespace {

// Byte classes. Order matters: an atom continues over every class >= kQuote.
enum Class : std::uint8_t { kInvalid, kSpace, kOpen, kClose, kQuote, kAtomByte };

constexpr std::array<std::uint8_t, 256> makeClasses() {
  std::array<std::uint8_t, 256> t{};
  for (int c = 0x21; c <= 0x7E; ++c)
    t[c] = kAtomByte;
  t[' '] = t['\t'] = t['\n'] = t['\r'] = t['\v'] = t['\f'] = kSpace;
  t['('] = kOpen;
  t[')'] = kClose;
  t['"'] = kQuote;
  return t;
}
constexpr std::array<std::uint8_t, 256> kClasses = makeClasses();

std::string byteName(unsigned char c) {
  char buf[48];
  if (c == 0) {
    std::snprintf(buf, sizeof buf, "NUL byte");
  } else if (c >= 0x80) {
    std::snprintf(buf, sizeof buf, "non-ASCII byte 0x%02X", c);
  } else {
    std::snprintf(buf, sizeof buf, "control byte 0x%02X", c);
  }
  return buf;
}

}  // namespace

std::string Error::describe() const {
  return "byte " + std::to_string(offset) + ": " + message;
}

std::string Expr::unescaped() const {
  const std::string_view raw = text();
  if (!isString()) return std::string(raw);
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    char c = raw[i];
    if (c == '\\' && i + 1 < raw.size()) {
      c = raw[++i];
      if (c == 'n')
        c = '\n';
      else if (c == 't')
        c = '\t';
      else if (c == 'r')
        c = '\r';
    }
    out.push_back(c);
  }
  return out;
}

bool Document::fail(std::size_t offset, std::string message) {
  error_.offset = offset;
  error_.message = std::move(message);
  count_ = 1;
  nodes_[0] = Node{0, 0, 0, 0, Kind::kList};
  return false;
}

// Aligned to a cache line: the hot loop's speed depends on where it falls (a 25% difference was measured
// between two links of identical code, the function at 0x...40 and at 0x...d0).
[[gnu::aligned(64)]] bool Document::parse(std::string_view text) {
  text_ = text;
  error_ = Error{};
  // Every node consumes at least one byte, so size + 1 nodes always suffice: the hot loop never checks.
  if (nodes_.empty()) nodes_.resize(1);
  if (text.size() >= 0xFFFFFFFFu) return fail(0, "message too large for 32-bit offsets");
  if (nodes_.size() < text.size() + 1) nodes_.resize(text.size() + 1);
  if (stack_.size() < limits_.maxDepth + 1) stack_.resize(limits_.maxDepth + 1);

  Node* const nodes = nodes_.data();
  Frame* const stack = stack_.data();
  const auto* const begin = reinterpret_cast<const unsigned char*>(text.data());
  const auto* const end = begin + text.size();
  const auto* p = begin;
  const std::size_t maxDepth = limits_.maxDepth;

  // The open list's state lives in registers: its node, its child count, and the slot (its firstChild or
  // its last child's next) that the next child's index goes into. Outer lists wait on the stack.
  nodes[0] = Node{0, 0, 0, 0, Kind::kList};
  std::uint32_t count = 1;
  std::uint32_t list = 0;
  std::uint32_t children = 0;
  std::uint32_t* slot = &nodes[0].firstChild;
  std::size_t depth = 0;

  while (p < end) {
    const unsigned char c = *p;
    switch (kClasses[c]) {
      case kSpace:
        ++p;
        break;
      case kOpen: {
        if (depth == maxDepth) return fail(p - begin, "lists nested deeper than " + std::to_string(maxDepth));
        const std::uint32_t idx = count++;
        Node& n = nodes[idx];
        n.offset = static_cast<std::uint32_t>(p - begin);
        n.kind = Kind::kList;
        *slot = idx;
        stack[depth++] = Frame{list, children + 1, &n.next};
        list = idx;
        children = 0;
        slot = &n.firstChild;
        ++p;
        break;
      }
      case kClose: {
        if (depth == 0) return fail(p - begin, "unexpected ')' without a matching '('");
        *slot = 0;
        nodes[list].length = children;
        const Frame& f = stack[--depth];
        list = f.list;
        children = f.children;
        slot = f.slot;
        ++p;
        if (p < end && *p == ' ') ++p;
        break;
      }
      case kAtomByte: {
        const auto* start = p++;
        while (p < end && kClasses[*p] >= kQuote)
          ++p;
        const std::uint32_t idx = count++;
        Node& n = nodes[idx];
        n.offset = static_cast<std::uint32_t>(start - begin);
        n.length = static_cast<std::uint32_t>(p - start);
        n.kind = Kind::kAtom;
        *slot = idx;
        slot = &n.next;
        ++children;
        if (p < end && *p == ' ') ++p;  // the usual separator, without another dispatch
        break;
      }
      case kQuote: {
        const auto* start = p++;
        while (p < end && *p != '"') {
          if (*p == '\\' && p + 1 < end) ++p;  // the escaped byte, whatever it is, but NUL
          if (*p == 0) return fail(p - begin, "NUL byte inside a quoted string");
          ++p;
        }
        if (p >= end) return fail(start - begin, "unterminated quoted string");
        const std::uint32_t idx = count++;
        Node& n = nodes[idx];
        n.offset = static_cast<std::uint32_t>(start - begin);
        n.length = static_cast<std::uint32_t>(p - start - 1);
        n.kind = Kind::kString;
        *slot = idx;
        slot = &n.next;
        ++children;
        ++p;
        break;
      }
      default:
        return fail(p - begin, byteName(c) + " outside a quoted string");
    }
  }
  if (depth != 0) {
    return fail(text.size(), "end of input inside the list opened at byte " +
                                 std::to_string(nodes[list].offset) + " (missing ')')");
  }
  *slot = 0;
  nodes[0].length = children;
  count_ = count;
  if (nodes[0].length == 0 && !limits_.allowEmpty) return fail(text.size(), "empty message (no expression)");
  return true;
}

}  // namespace roost::sexp
