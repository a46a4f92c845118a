#pragma once
// Reads conf/gaits/*.xml into Gait values. Every error names the file and line: a malformed document, an
// unknown element or attribute, a bad, NaN or out-of-range number, an unknown joint or posture.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "roost/motion/gait.hpp"
#include "roost/motion/motion_error.hpp"

namespace roost::motion {

// Throws MotionFileError.
Gait parseGait(std::string_view xml, const std::string& sourceName);
Gait loadGaitFile(const std::filesystem::path& path);

// Every *.xml of `dir` by gait name; bad files are left out and their errors returned.
std::map<std::string, Gait> loadGaitDirectory(const std::filesystem::path& dir,
                                              std::vector<std::string>& errors);

}  // namespace roost::motion
