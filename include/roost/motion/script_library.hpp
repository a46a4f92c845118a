#pragma once
// All joint-angle scripts of a folder (conf/motions/*.mot), by name, with "mirror OTHER" files resolved.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "roost/motion/script.hpp"

namespace roost::motion {

class ScriptLibrary {
 public:
  // Loads every *.mot file of `dir`. A file that fails to parse (or mirrors an unknown script) is left out
  // and its error returned as "FILE:LINE:COL: what"; the others are kept.
  std::vector<std::string> loadDirectory(const std::filesystem::path& dir);

  // Adds a parsed script; a "mirror" script is resolved against the scripts already present or added later
  // by resolveMirrors().
  void add(MotionScript script);
  std::vector<std::string> resolveMirrors();

  const MotionScript* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, MotionScript> scripts_;
  std::vector<MotionScript> pendingMirrors_;
};

}  // namespace roost::motion
