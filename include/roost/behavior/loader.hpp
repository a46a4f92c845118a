#pragma once
// Loads a behavior file: XML well-formedness and the schema (docs/schema/behavior.xsd, compiled in) via
// libxml2, then the checks the schema cannot do: leaf types, parameters (type, range, required), predicate
// names in expressions, references, duplicate names, cycles, depth. Every error names file and line.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/diagnostic.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/behavior/tree.hpp"

namespace roost::behavior {

struct LoadOptions {
  std::string root;  // root behavior to use; empty: the file's `root` attribute, else its first behavior
};

struct LoadResult {
  std::unique_ptr<Tree> tree;           // null when there was an error
  std::vector<Diagnostic> diagnostics;  // errors and warnings

  bool ok() const { return tree != nullptr; }
  std::string errorText() const { return format(diagnostics); }
};

LoadResult loadTreeFile(const std::string& path, const Registry& registry, const LoadOptions& options = {});
LoadResult loadTreeString(std::string_view xml, const std::string& sourceName, const Registry& registry,
                          const LoadOptions& options = {});

// The XSD the loader validates against (identical to docs/schema/behavior.xsd).
std::string_view behaviorSchema();

// Deepest allowed nesting of behaviors (root to leaf), so a tick's recursion stays bounded.
inline constexpr int kMaxTreeDepth = 64;

}  // namespace roost::behavior
