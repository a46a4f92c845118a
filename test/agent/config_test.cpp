#include "roost/agent/config.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace roost::agent {
namespace {

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("roost_config_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) + ".xml");
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

std::string errorOf(const std::string& text) {
  TempFile file(text);
  try {
    loadAgentConfig(file.path());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(AgentConfig, ShippedConfigurationHasElevenPlayersWithLegalRobotTypes) {
  const auto config = loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml");
  ASSERT_EQ(config.players.size(), 11u);
  EXPECT_EQ(config.player(1).playerClass, "keeper");
  EXPECT_DOUBLE_EQ(config.player(1).beamX, -14.0);
  // rcssserver3d's heterogeneous rules: at least 3 types, at most 7 of one type, at most 9 of two types.
  std::map<int, int> perType;
  for (const auto& [unum, p] : config.players)
    ++perType[p.robotType];
  EXPECT_GE(perType.size(), 3u);
  std::vector<int> counts;
  for (const auto& [type, n] : perType)
    counts.push_back(n);
  std::sort(counts.rbegin(), counts.rend());
  EXPECT_LE(counts[0], 7);
  EXPECT_LE(counts[0] + counts[1], 9);
}

// A match against the baseline compares the trees: the same robot type for every uniform number (until
// session 11 the baseline fielded types 1 and 3, which never got up; docs/soccer.md).
TEST(AgentConfig, TheBaselineFieldsOurTeamsBodies) {
  const auto ours = loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml");
  const auto baseline = loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent-baseline.xml");
  ASSERT_EQ(baseline.players.size(), ours.players.size());
  for (const auto& [unum, p] : ours.players) {
    EXPECT_EQ(baseline.player(unum).robotType, p.robotType) << "#" << unum;
    EXPECT_DOUBLE_EQ(baseline.player(unum).beamX, p.beamX) << "#" << unum;
    EXPECT_DOUBLE_EQ(baseline.player(unum).beamY, p.beamY) << "#" << unum;
  }
}

TEST(AgentConfig, ReadsPlayersAndGain) {
  TempFile file(R"(<agent><controller gain="5.5"/><players>
      <player unum="3" type="2" class="defender" x="-9" y="2.5" rot="45"/></players></agent>)");
  const auto config = loadAgentConfig(file.path());
  EXPECT_DOUBLE_EQ(config.controllerGain, 5.5);
  const auto p = config.player(3);
  EXPECT_EQ(p.robotType, 2);
  EXPECT_EQ(p.playerClass, "defender");
  EXPECT_DOUBLE_EQ(p.beamX, -9);
  EXPECT_DOUBLE_EQ(p.beamY, 2.5);
  EXPECT_DOUBLE_EQ(p.beamRotDeg, 45);
}

TEST(AgentConfig, UnlistedPlayersGetDistinctHomePositionsOnTheOwnHalf) {
  AgentConfig config;
  std::set<std::pair<double, double>> spots;
  for (int unum = 1; unum <= 11; ++unum) {
    const auto p = config.player(unum);
    EXPECT_LE(p.beamX, 0.0);
    EXPECT_GE(p.beamX, -15.0);
    spots.insert({p.beamX, p.beamY});
  }
  EXPECT_EQ(spots.size(), 11u);
}

// Session 6: each body plays its own get-up (motion's defaults and their _typeT variants), re-tuned with the
// referee's self-collision foul; the session-5 override (getup_back_type4 on every body) is gone.
TEST(AgentConfig, ShippedConfigurationLetsEachBodyPlayItsOwnGetUp) {
  const auto config = loadAgentConfig(std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml");
  EXPECT_TRUE(config.getUpFront.empty()) << "motion's default";
  EXPECT_TRUE(config.getUpBack.empty()) << "motion's default";
  const auto motions = std::filesystem::path(config.confDir) / "motions";
  for (const char* name : {"getup_front", "getup_back", "getup_back_type4"})
    EXPECT_TRUE(std::filesystem::is_regular_file(motions / (std::string(name) + ".mot"))) << name;
}

TEST(AgentConfig, ReadsTheGetUpScriptsAndRejectsOnesThatDoNotExist) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("roost_config_getup_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "motions");
  std::ofstream(dir / "motions" / "rise.mot") << "posture=stand wait=1\n";
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up front=\"rise\" back=\"rise\"/>\n</agent>\n";
  const auto config = loadAgentConfig((dir / "agent.xml").string());
  EXPECT_EQ(config.getUpFront, "rise");
  EXPECT_EQ(config.getUpBack, "rise");
  std::ofstream(dir / "agent.xml") << "<agent>\n\n<get-up back=\"nosuch\"/>\n</agent>\n";
  try {
    loadAgentConfig((dir / "agent.xml").string());
    ADD_FAILURE() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("agent.xml:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("'nosuch'"), std::string::npos) << what;
  }
  std::filesystem::remove_all(dir);
}

TEST(AgentConfig, ReadsTheRestHoldForARobotAtTheFeetAndRejectsBadValues) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("roost_config_hold_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "none.xml") << "<agent>\n<get-up/>\n</agent>\n";
  EXPECT_FALSE(loadAgentConfig((dir / "none.xml").string()).holdRestWhileRobotAtFeet) << "motion's default";
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up hold_for_robot_at_feet=\"2.5\"/>\n</agent>\n";
  EXPECT_EQ(loadAgentConfig((dir / "agent.xml").string()).holdRestWhileRobotAtFeet, 2.5);
  EXPECT_FALSE(loadAgentConfig((dir / "none.xml").string()).rollFirstIfRobotAtFeet) << "motion's default";
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up roll_if_robot_at_feet=\"true\"/>\n</agent>\n";
  EXPECT_EQ(loadAgentConfig((dir / "agent.xml").string()).rollFirstIfRobotAtFeet, true);
  EXPECT_FALSE(loadAgentConfig((dir / "agent.xml").string()).rollFirstIfBallAtFeet);
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up roll_if_ball_at_feet=\"false\"/>\n</agent>\n";
  EXPECT_EQ(loadAgentConfig((dir / "agent.xml").string()).rollFirstIfBallAtFeet, false);
  EXPECT_FALSE(loadAgentConfig((dir / "agent.xml").string()).rollFirstFromBack) << "motion's default";
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up roll_always=\"true\"/>\n</agent>\n";
  EXPECT_EQ(loadAgentConfig((dir / "agent.xml").string()).rollFirstFromBack, true);
  EXPECT_FALSE(loadAgentConfig((dir / "agent.xml").string()).rollAfterFailedBack) << "motion's default";
  std::ofstream(dir / "agent.xml") << "<agent>\n<get-up roll_after_failed=\"1\"/>\n</agent>\n";
  EXPECT_EQ(loadAgentConfig((dir / "agent.xml").string()).rollAfterFailedBack, 1);
  std::ofstream(dir / "agent.xml") << "<agent>\n\n<get-up roll_after_failed=\"-2\"/>\n</agent>\n";
  EXPECT_THROW(loadAgentConfig((dir / "agent.xml").string()), ConfigError);
  std::ofstream(dir / "agent.xml") << "<agent>\n\n<get-up roll_if_robot_at_feet=\"often\"/>\n</agent>\n";
  EXPECT_THROW(loadAgentConfig((dir / "agent.xml").string()), ConfigError);
  for (const char* bad : {"-1", "nan", "11", "soon"}) {
    std::ofstream(dir / "agent.xml") << "<agent>\n\n<get-up hold_for_robot_at_feet=\"" << bad
                                     << "\"/>\n</agent>\n";
    try {
      loadAgentConfig((dir / "agent.xml").string());
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("agent.xml:3:"), std::string::npos) << what;
      EXPECT_NE(what.find("hold_for_robot_at_feet"), std::string::npos) << what;
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(AgentConfig, ErrorsNameFileAndLine) {
  const std::string text = "<agent>\n<players>\n<player unum=\"12\" x=\"-1\"/>\n</players>\n</agent>\n";
  TempFile file(text);
  try {
    loadAgentConfig(file.path());
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.path() + ":3:"), std::string::npos) << what;
    EXPECT_NE(what.find("unum"), std::string::npos) << what;
  }
}

TEST(AgentConfig, RejectsBadInput) {
  EXPECT_NE(errorOf("<agent><players><player unum=\"1\"/></players></agent>").find("'x'"), std::string::npos);
  EXPECT_NE(errorOf("<agent><controller gain=\"nan\"/></agent>").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("<agent><controller gain=\"3x\"/></agent>").find("finite"), std::string::npos);
  EXPECT_NE(
      errorOf("<agent><players><player unum=\"1\" x=\"-1\"/><player unum=\"1\" x=\"-2\"/></players></agent>")
          .find("twice"),
      std::string::npos);
  EXPECT_NE(errorOf("<agent><players><player unum=\"1\" x=\"3\"/></players></agent>").find("outside"),
            std::string::npos);
  EXPECT_NE(errorOf("<agent><bogus/></agent>").find("unexpected <bogus>"), std::string::npos);
  EXPECT_NE(errorOf("<team/>").find("<agent>"), std::string::npos);
  const std::string malformed = errorOf("<agent>\n<players>\n</agent>");
  EXPECT_NE(malformed.find("malformed XML"), std::string::npos) << malformed;
  EXPECT_NE(malformed.find(":3:"), std::string::npos) << malformed;
}

TEST(AgentConfig, MissingFileIsReported) {
  try {
    loadAgentConfig("/nonexistent/agent.xml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/agent.xml"), std::string::npos);
  }
}

}  // namespace
}  // namespace roost::agent
