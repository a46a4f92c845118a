#include "roost/motion/script_library.hpp"

#include <algorithm>

namespace roost::motion {

std::vector<std::string> ScriptLibrary::loadDirectory(const std::filesystem::path& dir) {
  std::vector<std::string> errors;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".mot") files.push_back(entry.path());
  }
  if (ec) {
    errors.push_back(dir.string() + ": cannot read directory: " + ec.message());
    return errors;
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      add(loadScriptFile(f));
    } catch (const MotionFileError& e) {
      errors.emplace_back(e.what());
    }
  }
  auto mirrorErrors = resolveMirrors();
  errors.insert(errors.end(), mirrorErrors.begin(), mirrorErrors.end());
  return errors;
}

void ScriptLibrary::add(MotionScript script) {
  if (!script.mirrorOf.empty()) {
    pendingMirrors_.push_back(std::move(script));
    return;
  }
  auto name = script.name;
  scripts_.insert_or_assign(std::move(name), std::move(script));
}

std::vector<std::string> ScriptLibrary::resolveMirrors() {
  std::vector<std::string> errors;
  for (auto& m : pendingMirrors_) {
    const auto it = scripts_.find(m.mirrorOf);
    if (it == scripts_.end()) {
      errors.push_back(m.source + ":1: mirrors unknown script '" + m.mirrorOf + "'");
      continue;
    }
    auto mirrored = it->second.mirrored(m.name);
    mirrored.source = m.source;
    scripts_.insert_or_assign(m.name, std::move(mirrored));
  }
  pendingMirrors_.clear();
  return errors;
}

const MotionScript* ScriptLibrary::find(const std::string& name) const {
  const auto it = scripts_.find(name);
  return it == scripts_.end() ? nullptr : &it->second;
}

std::vector<std::string> ScriptLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [name, script] : scripts_)
    out.push_back(name);
  return out;
}

}  // namespace roost::motion
