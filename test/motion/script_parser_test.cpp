#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "roost/motion/posture.hpp"
#include "roost/motion/script.hpp"
#include "roost/motion/script_library.hpp"

namespace roost::motion {
namespace {

using robot::degToRad;
using robot::JointId;

MotionScript parse(const std::string& text) {
  return parseScript(text, "test.mot", "test");
}

// Parses `text` expecting a MotionFileError at `line` (and `column` if > 0) whose message contains `what`.
void expectError(const std::string& text, int line, int column, const std::string& what) {
  try {
    parse(text);
    FAIL() << "no error for: " << text;
  } catch (const MotionFileError& e) {
    EXPECT_EQ(e.file(), "test.mot");
    EXPECT_EQ(e.line(), line) << e.what();
    if (column > 0) {
      EXPECT_EQ(e.column(), column) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("test.mot:" + std::to_string(line) + ":", 0), 0u) << e.what();
  }
}

TEST(ScriptParser, TargetsWaitSpeedTolerance) {
  const auto s = parse("# comment\n\nllj3=25 rlj4=-50@120 wait=0.5 tol=2 min=0.1  # trailing\nhj1=10\n");
  ASSERT_EQ(s.lines.size(), 2u);
  const auto& l = s.lines[0];
  EXPECT_EQ(l.sourceLine, 3);
  ASSERT_EQ(l.targets.size(), 2u);
  EXPECT_EQ(l.targets[0].joint, JointId::kLLeg3);
  EXPECT_NEAR(l.targets[0].angle, degToRad(25), 1e-12);
  EXPECT_DOUBLE_EQ(l.targets[0].maxSpeed, 0.0);
  EXPECT_EQ(l.targets[1].joint, JointId::kRLeg4);
  EXPECT_NEAR(l.targets[1].angle, degToRad(-50), 1e-12);
  EXPECT_NEAR(l.targets[1].maxSpeed, degToRad(120), 1e-12);
  EXPECT_DOUBLE_EQ(l.wait, 0.5);
  EXPECT_DOUBLE_EQ(l.minTime, 0.1);
  EXPECT_NEAR(l.tolerance, degToRad(2), 1e-12);
  EXPECT_EQ(s.lines[1].sourceLine, 4);
  EXPECT_DOUBLE_EQ(s.lines[1].wait, kDefaultScriptWait);
  EXPECT_DOUBLE_EQ(s.lines[1].tolerance, kDefaultScriptTolerance);
  EXPECT_FALSE(l.lean);
  const auto leaning = parse("posture=stand lean=-4.5\n");
  ASSERT_TRUE(leaning.lines[0].lean);
  EXPECT_NEAR(*leaning.lines[0].lean, degToRad(-4.5), 1e-12);
}

TEST(ScriptParser, SymmetricNamesMirrorTheRightSide) {
  const auto s = parse("lj2=10 aj4=-30 lj3=20 speed=100\n");
  const auto& t = s.lines[0].targets;
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].joint, JointId::kLLeg2);
  EXPECT_NEAR(t[0].angle, degToRad(10), 1e-12);
  EXPECT_EQ(t[1].joint, JointId::kRLeg2);
  EXPECT_NEAR(t[1].angle, degToRad(-10), 1e-12);
  EXPECT_EQ(t[3].joint, JointId::kRArm4);
  EXPECT_NEAR(t[3].angle, degToRad(30), 1e-12);
  EXPECT_EQ(t[5].joint, JointId::kRLeg3);
  EXPECT_NEAR(t[5].angle, degToRad(20), 1e-12);
  for (const auto& x : t)
    EXPECT_NEAR(x.maxSpeed, degToRad(100), 1e-12);
}

TEST(ScriptParser, PostureThenOverride) {
  const auto s = parse("posture=stand llj3=40@50\n");
  const auto& t = s.lines[0].targets;
  EXPECT_EQ(t.size(), robot::kHingeCount);
  for (const auto& x : t) {
    if (x.joint == JointId::kLLeg3) {
      EXPECT_NEAR(x.angle, degToRad(40), 1e-12);
      EXPECT_NEAR(x.maxSpeed, degToRad(50), 1e-12);
    } else {
      EXPECT_DOUBLE_EQ(x.angle, standPosture()[robot::index(x.joint)]);
      EXPECT_DOUBLE_EQ(x.maxSpeed, 0.0);
    }
  }
}

// The get-up marks: from the fail=lying line on a lying robot has failed; entry=after_shuffle is where the
// get-up after a shuffle starts. Both survive formatScript and mirroring.
TEST(ScriptParser, GetUpMarks) {
  const auto s = parse("llj3=10\nllj3=20 entry=after_shuffle\nllj3=30\nllj3=40 fail=lying\nllj3=50\n");
  EXPECT_EQ(s.entryAfterShuffleLine(), 1u);
  EXPECT_EQ(s.failIfLyingFrom(), std::optional<std::size_t>(3));
  EXPECT_TRUE(s.lines[3].failIfLying);
  EXPECT_FALSE(s.lines[4].failIfLying);
  for (const auto& again : {parse(formatScript(s)), s.mirrored("m")}) {
    EXPECT_EQ(again.entryAfterShuffleLine(), 1u);
    EXPECT_EQ(again.failIfLyingFrom(), std::optional<std::size_t>(3));
  }
  const auto plain = parse("llj3=10\n");
  EXPECT_EQ(plain.entryAfterShuffleLine(), 0u);
  EXPECT_FALSE(plain.failIfLyingFrom());
}

TEST(ScriptParser, BadInputsNameLineAndColumn) {
  expectError("llj3=25\nxyz=3\n", 2, 1, "unknown joint or option 'xyz'");
  expectError("llj3=abc\n", 1, 6, "bad number 'abc'");
  expectError("llj3=nan\n", 1, 6, "");
  expectError("llj3=inf\n", 1, 6, "finite");
  expectError("llj3=1e999\n", 1, 6, "");
  expectError("\n\nllj4=30\n", 3, 1, "outside its stops");
  expectError("llj3=10 llj3=20\n", 1, 9, "set twice");
  expectError("llj3\n", 1, 1, "expected KEY=VALUE");
  expectError("llj3=10 wait=-1\n", 1, 14, "wait must be in");
  expectError("llj3=10 wait=100\n", 1, 14, "wait must be in");
  expectError("llj3=10@0\n", 1, 9, "joint speed must be in");
  expectError("llj3=10@400\n", 1, 9, "joint speed must be in");
  expectError("llj3=10@\n", 1, 9, "bad number");
  expectError("llj3=10 tol=0\n", 1, 13, "tol must be in");
  expectError("llj3=10 speed=1000\n", 1, 15, "speed must be in");
  expectError("llj3=10 lean=50\n", 1, 14, "lean must be in [-45, 45] deg");
  expectError("llj3=10 lean=nan\n", 1, 14, "");
  expectError("posture=fly\n", 1, 9, "unknown posture 'fly'");
  expectError("llj3=10 fail=up\n", 1, 14, "fail must be 'lying'");
  expectError("llj3=10 entry=start\n", 1, 15, "entry must be 'after_shuffle'");
  expectError("llj3=10 entry=after_shuffle\nllj3=20 entry=after_shuffle\n", 2, 1, "already set");
  expectError("llj3=10\nmirror other\n", 2, 1, "only statement");
  expectError("mirror other\nllj3=10\n", 2, 1, "only statement");
  expectError("mirror\n", 1, 1, "expected 'mirror SCRIPT_NAME'");
  expectError("llj3=10 \x01\n", 1, 9, "unexpected byte 0x1");
  expectError("# only a comment\n\n", 3, 0, "no lines");
  expectError("", 1, 0, "no lines");
}

TEST(ScriptParser, MirroredSwapsSidesAndSigns) {
  const auto s = parse("llj2=12 llj3=30 hj1=20 laj2=40\n");
  const auto m = s.mirrored("m");
  const auto& t = m.lines[0].targets;
  EXPECT_EQ(t[0].joint, JointId::kRLeg2);
  EXPECT_NEAR(t[0].angle, degToRad(-12), 1e-12);
  EXPECT_EQ(t[1].joint, JointId::kRLeg3);
  EXPECT_NEAR(t[1].angle, degToRad(30), 1e-12);
  EXPECT_EQ(t[2].joint, JointId::kHead1);
  EXPECT_NEAR(t[2].angle, degToRad(-20), 1e-12);
  EXPECT_EQ(t[3].joint, JointId::kRArm2);
  EXPECT_NEAR(t[3].angle, degToRad(-40), 1e-12);
  // Mirroring twice gives the original back.
  const auto mm = m.mirrored("mm");
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(mm.lines[0].targets[i].joint, s.lines[0].targets[i].joint);
    EXPECT_NEAR(mm.lines[0].targets[i].angle, s.lines[0].targets[i].angle, 1e-12);
  }
}

TEST(ScriptParser, FormatRoundTrips) {
  const auto s = parse("posture=stand llj3=40@50 wait=0.7 min=0.2 tol=4 lean=3\nrlj6=-5\n");
  const auto again = parse(formatScript(s));
  ASSERT_EQ(again.lines.size(), s.lines.size());
  for (std::size_t l = 0; l < s.lines.size(); ++l) {
    EXPECT_NEAR(again.lines[l].wait, s.lines[l].wait, 1e-9);
    EXPECT_NEAR(again.lines[l].minTime, s.lines[l].minTime, 1e-9);
    EXPECT_NEAR(again.lines[l].tolerance, s.lines[l].tolerance, 1e-9);
    ASSERT_EQ(again.lines[l].lean.has_value(), s.lines[l].lean.has_value());
    if (s.lines[l].lean) {
      EXPECT_NEAR(*again.lines[l].lean, *s.lines[l].lean, 1e-9);
    }
    ASSERT_EQ(again.lines[l].targets.size(), s.lines[l].targets.size());
    for (std::size_t i = 0; i < s.lines[l].targets.size(); ++i) {
      EXPECT_EQ(again.lines[l].targets[i].joint, s.lines[l].targets[i].joint);
      EXPECT_NEAR(again.lines[l].targets[i].angle, s.lines[l].targets[i].angle, 1e-9);
      EXPECT_NEAR(again.lines[l].targets[i].maxSpeed, s.lines[l].targets[i].maxSpeed, 1e-9);
    }
  }
}

TEST(ScriptLibrary, ShippedScriptsLoadAndMirror) {
  ScriptLibrary lib;
  const auto errors = lib.loadDirectory(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "motions");
  for (const auto& e : errors)
    ADD_FAILURE() << e;
  for (const char* name : {"stand", "getup_front", "getup_back", "kick_left", "kick_right"}) {
    EXPECT_NE(lib.find(name), nullptr) << name;
  }
  const auto* left = lib.find("kick_left");
  const auto* right = lib.find("kick_right");
  ASSERT_TRUE(left && right);
  ASSERT_EQ(left->lines.size(), right->lines.size());
  for (std::size_t l = 0; l < left->lines.size(); ++l) {
    for (std::size_t i = 0; i < left->lines[l].targets.size(); ++i) {
      const auto& a = left->lines[l].targets[i];
      const auto& b = right->lines[l].targets[i];
      EXPECT_EQ(b.joint, robot::mirrorJoint(a.joint));
      EXPECT_NEAR(b.angle, robot::mirrorSign(a.joint) * a.angle, 1e-12);
    }
  }
  // The stand script and the built-in stand posture agree.
  const auto* stand = lib.find("stand");
  ASSERT_TRUE(stand);
  for (const auto& t : stand->lines.back().targets) {
    EXPECT_NEAR(t.angle, standPosture()[robot::index(t.joint)], 1e-12) << robot::joint(t.joint).perceptor;
  }
}

// Session 13: the rock-up after a shuffle is each body's getup_back with a shorter rest (0.6 s, not
// 1.05 s) on its entry=after_shuffle line and nothing else, so that a tuning of getup_back is not left
// behind in its after-shuffle copy.
TEST(ScriptLibrary, TheAfterShuffleGetUpsAreTheirBackGetUpWithAShorterRest) {
  ScriptLibrary lib;
  lib.loadDirectory(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "motions");
  for (const std::string suffix : {"", "_type1", "_type3", "_type4"}) {
    const auto* back = lib.find("getup_back" + suffix);
    const auto* after = lib.find("getup_back_after_shuffle" + suffix);
    ASSERT_TRUE(back && after) << suffix;
    ASSERT_EQ(back->lines.size(), after->lines.size()) << suffix;
    const std::size_t entry = back->entryAfterShuffleLine();
    EXPECT_GT(entry, 0u) << suffix;
    EXPECT_EQ(after->entryAfterShuffleLine(), entry) << suffix;
    for (std::size_t l = 0; l < back->lines.size(); ++l) {
      const auto& a = back->lines[l];
      const auto& b = after->lines[l];
      ASSERT_EQ(a.targets.size(), b.targets.size()) << suffix << " line " << l;
      for (std::size_t i = 0; i < a.targets.size(); ++i) {
        EXPECT_EQ(a.targets[i].joint, b.targets[i].joint) << suffix << " line " << l;
        EXPECT_EQ(a.targets[i].angle, b.targets[i].angle) << suffix << " line " << l;
        EXPECT_EQ(a.targets[i].maxSpeed, b.targets[i].maxSpeed) << suffix << " line " << l;
      }
      EXPECT_EQ(a.tolerance, b.tolerance) << suffix << " line " << l;
      EXPECT_EQ(a.lean, b.lean) << suffix << " line " << l;
      EXPECT_EQ(a.failIfLying, b.failIfLying) << suffix << " line " << l;
      if (l == entry) {
        EXPECT_LT(b.wait, a.wait) << suffix;
        EXPECT_NEAR(b.wait, 0.6, 1e-9) << suffix;
        EXPECT_NEAR(b.minTime, 0.6, 1e-9) << suffix;
      } else {
        EXPECT_EQ(a.wait, b.wait) << suffix << " line " << l;
        EXPECT_EQ(a.minTime, b.minTime) << suffix << " line " << l;
      }
    }
  }
}

TEST(ScriptLibrary, BadFileReportedOthersKept) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("roost_motion_lib_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const char* text) {
    FILE* f = std::fopen((dir / name).c_str(), "w");
    std::fputs(text, f);
    std::fclose(f);
  };
  write("good.mot", "llj3=10\n");
  write("bad.mot", "llj3=10\nllj3=oops\n");
  write("orphan.mot", "mirror missing\n");
  write("notes.txt", "not a script\n");
  ScriptLibrary lib;
  const auto errors = lib.loadDirectory(dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("bad.mot:2:6: bad number 'oops'"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("orphan.mot:1: mirrors unknown script 'missing'"), std::string::npos) << errors[1];
  EXPECT_NE(lib.find("good"), nullptr);
  EXPECT_EQ(lib.find("bad"), nullptr);
  EXPECT_EQ(lib.names().size(), 1u);
}

TEST(ScriptLibrary, MissingDirectoryIsAnError) {
  ScriptLibrary lib;
  const auto errors = lib.loadDirectory("/nonexistent/roost/motions");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("/nonexistent/roost/motions"), std::string::npos);
}

}  // namespace
}  // namespace roost::motion
