#pragma once
// Appends S-expressions to a std::string.
//
// Separators are inserted automatically: a space before an atom or number that follows another element
// of the same list; before a nested list after an atom always, after another list only in
// Spacing::kSpaced ("(GS (sl 0) (sr 0))", rcssserver3d's style), not in Spacing::kCompact
// ("(init (unum 1)(teamname UTA))", the agents' style). Top-level lists are never separated; top-level
// atoms and strings are, from each other.

#include <cstdint>
#include <string>
#include <string_view>

namespace roost::sexp {

enum class Spacing : std::uint8_t { kSpaced, kCompact };

class Writer {
 public:
  explicit Writer(std::string& out, Spacing spacing = Spacing::kSpaced) : out_(out), spacing_(spacing) {}

  Writer& open();                       // "("
  Writer& open(std::string_view head);  // "(head"
  Writer& close();                      // ")"
  // An atom, written as given: the caller guarantees it contains no whitespace, parentheses or bytes
  // outside 0x21-0x7E (see isPlainAtom).
  Writer& atom(std::string_view text);
  // A quoted string with '"' and '\\' escaped.
  Writer& string(std::string_view text);
  Writer& integer(long long value);
  // Fixed notation with the given number of decimals, like printf("%.2f"): "-0.00", "12.30".
  Writer& fixed(double value, int decimals = 2);
  // The shortest text that parses back to exactly this double: "0", "-14", "4.93203e-08".
  Writer& shortest(double value);
  // Bytes appended verbatim, with no separator logic.
  Writer& raw(std::string_view text);

  std::size_t depth() const { return depth_; }
  std::string& out() { return out_; }

 private:
  void separate(bool isList);

  std::string& out_;
  Spacing spacing_;
  std::size_t depth_ = 0;
  bool needSeparator_ = false;  // the current list already has an element
  bool lastWasList_ = false;    // that element is a list
};

// Whether text can be written as a bare atom that parses back to the same atom.
bool isPlainAtom(std::string_view text);

// The same conversions as Writer::fixed / Writer::shortest, appended to out without separators.
void appendFixed(std::string& out, double value, int decimals);
void appendShortest(std::string& out, double value);

}  // namespace roost::sexp
