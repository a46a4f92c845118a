#pragma once
// Joint-angle scripts (conf/motions/*.mot): the data, the parser and mirroring. The grammar is in
// docs/motion.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/motion/motion_error.hpp"
#include "roost/robot/joints.hpp"

namespace roost::motion {

struct ScriptTarget {
  robot::JointId joint;
  double angle;     // rad, inside the joint's stops
  double maxSpeed;  // rad/s; 0 = only the controller's limit
};

struct ScriptLine {
  int sourceLine = 0;  // 1-based line in the file
  std::vector<ScriptTarget> targets;
  double wait = 0;       // s: the line ends after this long even if its targets are not reached
  double minTime = 0;    // s: the line lasts at least this long
  double tolerance = 0;  // rad: a target counts as reached within this
  // rad, set by `lean=DEG`: during this line the ankles hold the torso at this forward lean (negative:
  // backwards) and upright sideways, from the gyroscope and accelerometer (MotionSystem's StanceBalance).
  std::optional<double> lean;
  // `fail=lying` (get-up scripts): from this line on, a robot the fall detector finds lying has failed to
  // get up, and MotionSystem's automatic get-up cuts the script there (e.g. the line after the rock-up).
  bool failIfLying = false;
  // `entry=after_shuffle` (back get-ups): the automatic get-up that follows the shuffle starts here.
  bool entryAfterShuffle = false;
};

struct MotionScript {
  std::string name;      // file stem, e.g. "kick_left"
  std::string source;    // file path or the name given to parseScript
  std::string mirrorOf;  // set for a file "mirror OTHER": resolved by ScriptLibrary
  std::vector<ScriptLine> lines;

  // Left and right swapped (robot::mirrorJoint / mirrorSign); a head yaw flips sign.
  MotionScript mirrored(std::string newName) const;
  // The first line marked fail=lying, or nullopt.
  std::optional<std::size_t> failIfLyingFrom() const;
  // The line marked entry=after_shuffle, or 0.
  std::size_t entryAfterShuffleLine() const;
};

inline constexpr double kDefaultScriptWait = 2.0;                        // s
inline constexpr double kDefaultScriptTolerance = robot::degToRad(3.0);  // rad
inline constexpr double kMaxScriptWait = 60.0;                           // s

// Throws MotionFileError naming `sourceName`, the line and the column of the first problem.
MotionScript parseScript(std::string_view text, std::string sourceName, std::string name);
MotionScript loadScriptFile(const std::filesystem::path& path);

// The script in the file syntax (one line per ScriptLine, angles in degrees).
std::string formatScript(const MotionScript& script);

}  // namespace roost::motion
