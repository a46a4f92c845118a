#include "roost/behavior/check.hpp"

#include "roost/behavior/loader.hpp"

namespace roost::behavior {

int checkTreeFile(const std::string& path, const Registry& registry, std::ostream& out,
                  const std::string& root) {
  LoadOptions options;
  options.root = root;
  LoadResult result = loadTreeFile(path, registry, options);
  if (result.tree) {
    out << path << ": root " << result.tree->rootName() << ", " << result.tree->nodeCount() << " behaviors\n";
    out << result.tree->describe();
  }
  int errors = 0;
  int warnings = 0;
  for (const Diagnostic& d : result.diagnostics)
    (d.warning ? warnings : errors) += 1;
  out << format(result.diagnostics);
  if (errors > 0 || !result.tree) {
    out << path << ": " << errors << " error(s), " << warnings << " warning(s); the file would be rejected\n";
    return 1;
  }
  out << path << ": OK";
  if (warnings > 0) out << " (" << warnings << " warning(s))";
  out << "\n";
  return 0;
}

}  // namespace roost::behavior
