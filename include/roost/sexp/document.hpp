#pragma once
// A zero-copy S-expression parser over a caller-owned byte buffer.
//
// Grammar (see docs/sexp.md): a message is a sequence of expressions; an expression is a list
// `( expr* )`, an atom (a run of printable ASCII bytes other than whitespace, `(`, `)`; a `"` inside an
// atom is part of it), or a quoted string `"..."` in which a backslash escapes the next byte. Whitespace is
// space, tab, CR, LF, VT and FF, and is optional between expressions. Any other byte outside a quoted
// string (NUL, control characters, DEL, bytes >= 0x80) is an error.
//
// The nodes live in a flat arena owned by the Document and reused by the next parse, so parsing a stream
// of messages allocates nothing once the arena has grown to the largest message. Atoms are string_views
// into the parsed buffer: the buffer must outlive every Expr taken from the Document, and a new parse
// invalidates them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "roost/sexp/number.hpp"

namespace roost::sexp {

struct Limits {
  std::size_t maxDepth = 64;  // lists nested deeper than this are rejected
  bool allowEmpty = false;    // whether a message without any expression is accepted
};

struct Error {
  std::size_t offset = 0;  // byte offset into the parsed text where the problem was found
  std::string message;

  // "byte 17: unexpected ')' ..."
  std::string describe() const;
};

enum class Kind : std::uint8_t { kList, kAtom, kString };

class Document;
class ExprIterator;

// A handle to one node of a parsed Document: a list, an atom or a quoted string. Cheap to copy.
// A default-constructed (or past-the-end) Expr is invalid: operator bool is false and every accessor
// returns an empty value (kind() says kList, size() 0).
class Expr {
 public:
  Expr() = default;

  explicit operator bool() const { return doc_ != nullptr; }
  Kind kind() const;
  bool isList() const { return doc_ && kind() == Kind::kList; }
  bool isAtom() const { return doc_ && kind() == Kind::kAtom; }
  bool isString() const { return doc_ && kind() == Kind::kString; }

  // Atom bytes, or the raw contents of a quoted string between its quotes (escapes not decoded);
  // empty for a list.
  std::string_view text() const;
  // The decoded value of a quoted string (escapes resolved); for an atom, its text.
  std::string unescaped() const;
  // Byte offset of the node in the parsed text (of its '(' for a list, of its '"' for a string).
  std::size_t offset() const;

  // List access. size() is the number of children (0 for atoms).
  std::size_t size() const;
  Expr first() const;
  Expr next() const;
  Expr operator[](std::size_t i) const;  // linear in i; invalid Expr when out of range
  // Text of the first child when that is an atom ("GS" in (GS ...)), else empty.
  std::string_view head() const;

  // Number conversion of an atom (a list or string gives an error).
  NumberResult<double> toDouble() const;
  NumberResult<int> toInt() const;

  // Iterates the children of a list: for (const Expr child : list) ...
  ExprIterator begin() const;
  ExprIterator end() const;

 private:
  friend class Document;
  friend class ExprIterator;
  Expr(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}
  const Document* doc_ = nullptr;
  std::uint32_t index_ = 0;
};

class ExprIterator {
 public:
  ExprIterator() = default;
  explicit ExprIterator(Expr e) : e_(e) {}
  Expr operator*() const { return e_; }
  ExprIterator& operator++() {
    e_ = e_.next();
    return *this;
  }
  bool operator==(const ExprIterator& o) const { return e_.doc_ == o.e_.doc_ && e_.index_ == o.e_.index_; }

 private:
  Expr e_;
};

inline ExprIterator Expr::begin() const {
  return ExprIterator(first());
}
inline ExprIterator Expr::end() const {
  return ExprIterator();
}

class Document {
 public:
  Document() = default;
  explicit Document(Limits limits) : limits_(limits) {}

  // Parses text (which must outlive the Exprs taken from this Document). Returns false on malformed
  // input; error() then says where and what. After a failed parse root() is an empty list.
  bool parse(std::string_view text);

  const Error& error() const { return error_; }
  // A virtual list whose children are the top-level expressions of the message.
  Expr root() const { return Expr(this, 0); }
  std::string_view text() const { return text_; }
  std::size_t nodeCount() const { return count_; }
  const Limits& limits() const { return limits_; }
  void setLimits(Limits limits) { limits_ = limits; }

 private:
  friend class Expr;
  struct Node {
    std::uint32_t offset;      // byte offset of the node
    std::uint32_t length;      // atom/string: byte length of text(); list: number of children
    std::uint32_t firstChild;  // 0: none (the root is never a child)
    std::uint32_t next;        // 0: none
    Kind kind;
  };
  struct Frame {  // an enclosing list while a nested one is parsed
    std::uint32_t list;
    std::uint32_t children;
    std::uint32_t* slot;
  };

  bool fail(std::size_t offset, std::string message);

  Limits limits_;
  std::string_view text_;
  std::vector<Node> nodes_;
  std::vector<Frame> stack_;
  std::uint32_t count_ = 0;
  Error error_;
};

inline Kind Expr::kind() const {
  return doc_ ? doc_->nodes_[index_].kind : Kind::kList;
}

inline std::string_view Expr::text() const {
  if (!doc_) return {};
  const auto& n = doc_->nodes_[index_];
  if (n.kind == Kind::kList) return {};
  return doc_->text_.substr(n.offset + (n.kind == Kind::kString ? 1 : 0), n.length);
}

inline std::size_t Expr::offset() const {
  return doc_ ? doc_->nodes_[index_].offset : 0;
}

inline std::size_t Expr::size() const {
  if (!doc_) return 0;
  const auto& n = doc_->nodes_[index_];
  return n.kind == Kind::kList ? n.length : 0;
}

inline Expr Expr::first() const {
  if (!doc_) return {};
  const auto& n = doc_->nodes_[index_];
  if (n.kind != Kind::kList || n.firstChild == 0) return {};
  return Expr(doc_, n.firstChild);
}

inline Expr Expr::next() const {
  if (!doc_) return {};
  const std::uint32_t n = doc_->nodes_[index_].next;
  return n == 0 ? Expr() : Expr(doc_, n);
}

inline Expr Expr::operator[](std::size_t i) const {
  Expr e = first();
  while (e && i > 0) {
    e = e.next();
    --i;
  }
  return e;
}

inline std::string_view Expr::head() const {
  const Expr f = first();
  return f.isAtom() ? f.text() : std::string_view();
}

inline NumberResult<double> Expr::toDouble() const {
  if (!isAtom()) return {0.0, "expected a number, found a list or string"};
  return parseDouble(text());
}

inline NumberResult<int> Expr::toInt() const {
  if (!isAtom()) return {0, "expected an integer, found a list or string"};
  return parseInt(text());
}

}  // namespace roost::sexp
