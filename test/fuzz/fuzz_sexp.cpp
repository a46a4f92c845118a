// Arbitrary bytes through the sexp parser: it must either reject with an offset inside the input or
// produce a tree whose every node lies inside the input and which writes back and parses again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "roost/sexp/document.hpp"
#include "roost/sexp/writer.hpp"

namespace {

void check(bool condition) {
  if (!condition) std::abort();
}

std::size_t walk(roost::sexp::Expr e, std::string_view text, roost::sexp::Writer& w, std::size_t depth) {
  check(e.offset() < text.size() || (depth == 0 && text.empty()));
  std::size_t nodes = 1;
  if (e.isList()) {
    std::size_t children = 0;
    if (depth > 0) w.open();
    for (const roost::sexp::Expr c : e) {
      nodes += walk(c, text, w, depth + 1);
      ++children;
    }
    check(children == e.size());
    if (depth > 0) w.close();
  } else {
    const std::string_view t = e.text();
    check(t.data() >= text.data() && t.data() + t.size() <= text.data() + text.size());
    if (e.isString()) {
      w.string(e.unescaped());
    } else {
      check(roost::sexp::isPlainAtom(t));
      (void)roost::sexp::parseDouble(t);
      (void)roost::sexp::parseInt(t);
      w.atom(t);
    }
  }
  return nodes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  roost::sexp::Document doc;
  if (!doc.parse(text)) {
    check(doc.error().offset <= size);
    check(!doc.error().message.empty());
    check(doc.root().size() == 0);
    return 0;
  }
  std::string out;
  roost::sexp::Writer w(out, roost::sexp::Spacing::kSpaced);
  const std::size_t nodes = walk(doc.root(), text, w, 0);
  check(nodes == doc.nodeCount());
  roost::sexp::Document again;
  check(again.parse(out));
  check(again.nodeCount() == doc.nodeCount());
  return 0;
}
