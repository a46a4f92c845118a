// The monitor stream against rcssserver3d's recorded monitor messages: the same node tree (by node kind)
// for the full scene and for updates, the same header fields, matrices in column-major order.
#include "roost/server/monitor_scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "roost/sexp/document.hpp"

namespace roost::server {
namespace {

using ::testing::HasSubstr;

std::string firstLine(const std::string& file) {
  std::ifstream in(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/" + file);
  std::string line;
  std::getline(in, line);
  return line;
}

// The node tree as "nd TRF[nd StaticMesh[]]..." without attributes or matrices.
std::string skeleton(const sexp::Expr& node) {
  std::string out = "nd";
  auto it = node.first().next();
  if (it && it.isAtom()) {
    out.push_back(' ');
    out.append(it.text());
    it = it.next();
  }
  out += "[";
  for (; it; it = it.next())
    if (it.head() == "nd") out += skeleton(it);
  return out + "]";
}

// The skeletons of the top-level scene nodes (the third top-level expression) of a monitor message.
std::vector<std::string> sceneSkeletons(const std::string& message, bool withTypeNames) {
  sexp::Document doc;
  EXPECT_TRUE(doc.parse(message)) << doc.error().describe();
  std::vector<std::string> nodes;
  for (const auto node : doc.root()[2]) {
    std::string out = skeleton(node);
    if (!withTypeNames) {
      for (const std::string name : {" TRF", " Light"}) {
        for (auto pos = out.find(name); pos != std::string::npos; pos = out.find(name))
          out.erase(pos, name.size());
      }
    }
    nodes.push_back(out);
  }
  return nodes;
}

// Indices of the recorded robots of type 4: their toes are not sent by roost-server (docs/monitor.md).
std::vector<std::size_t> recordedToeRobots() {
  sexp::Document doc;
  const std::string full = firstLine("monitor_full_scene_22_robots.txt");
  EXPECT_TRUE(doc.parse(full));
  std::vector<std::size_t> out;
  std::size_t i = 0;
  for (const auto node : doc.root()[2]) {
    const auto begin = node.offset();
    const auto end = node.next() ? node.next().offset() : full.size();
    if (full.substr(begin, end - begin).find("naobody4") != std::string::npos) out.push_back(i);
    ++i;
  }
  return out;
}

constexpr std::size_t kFirstRobotNode = 36;  // static nodes, then the ball, then the robots

// The recorded nodes against ours: static part and ball node by node; every robot of type 0-3 like ours.
void expectSameTree(const std::vector<std::string>& ours, const std::vector<std::string>& recorded) {
  ASSERT_EQ(ours.size(), recorded.size());
  const auto toes = recordedToeRobots();
  EXPECT_EQ(toes.size(), 6u);
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    if (i < kFirstRobotNode) {
      EXPECT_EQ(ours[i], recorded[i]) << "node " << i;
    } else if (std::find(toes.begin(), toes.end(), i) == toes.end()) {
      EXPECT_EQ(ours[kFirstRobotNode], recorded[i]) << "robot node " << i;
    }
  }
}

MonitorFrame twentyTwoRobots() {
  MonitorFrame f;
  f.time = 31.0005;
  f.teamLeft = "UTA";
  f.teamRight = "UTB";
  f.ball = {0, 0, 0.0417605};
  for (const auto side : {protocol::Side::kLeft, protocol::Side::kRight}) {
    for (int unum = 1; unum <= 11; ++unum) {
      MonitorRobot r;
      r.unum = unum;
      r.side = side;
      for (auto& p : r.parts)
        p = Eigen::Translation3d(unum, side == protocol::Side::kLeft ? -1 : 1, 0.3) *
            Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
      f.robots.push_back(r);
    }
  }
  return f;
}

TEST(MonitorScene, FullSceneHasTheTreeOfTheRecordedOneWith22Robots) {
  MonitorStream stream;
  std::string out;
  stream.write(twentyTwoRobots(), out);
  expectSameTree(sceneSkeletons(out, true),
                 sceneSkeletons(firstLine("monitor_full_scene_22_robots.txt"), true));
  // The environment header as rcssserver3d sends it to a new monitor.
  const std::string recorded = firstLine("monitor_full_scene_22_robots.txt");
  const std::string header = recorded.substr(0, recorded.find("(RSG 0 1)"));
  EXPECT_EQ(out.substr(0, out.find("(RSG 0 1)")), header.substr(0, header.find("(time ")) + "(time 31.0005)" +
                                                      header.substr(header.find("(team_left")));
  EXPECT_THAT(out, HasSubstr("(resetMaterials matNum7 matRight matType0 naowhite)"));
}

TEST(MonitorScene, UpdatesRepeatTheTreeOfTheRecordedOnesAndOnlyTheChangedHeaderFields) {
  MonitorStream stream;
  std::string out;
  auto frame = twentyTwoRobots();
  stream.write(frame, out);
  out.clear();
  frame.time = 31.02;
  stream.write(frame, out);
  EXPECT_EQ(out.rfind("((time 31.02))(RDS 0 1)(", 0), 0u) << out.substr(0, 80);
  expectSameTree(sceneSkeletons(out, false), sceneSkeletons(firstLine("monitor_updates.txt"), false));

  out.clear();
  frame.playMode = protocol::PlayMode::kPlayOn;
  frame.scoreRight = 1;
  stream.write(frame, out);
  EXPECT_EQ(out.rfind("((time 31.02)(score_right 1)(play_mode 3))(RDS 0 1)", 0), 0u) << out.substr(0, 80);

  // A robot leaving changes the tree: a full scene again.
  out.clear();
  frame.robots.pop_back();
  stream.write(frame, out);
  EXPECT_THAT(out, HasSubstr("(RSG 0 1)"));
  out.clear();
  stream.requestFullState();
  stream.write(frame, out);
  EXPECT_EQ(out.rfind("((FieldLength 30)", 0), 0u);
}

TEST(MonitorScene, MatricesAreColumnMajorWithTheTranslationInElements12To14) {
  std::string out;
  appendMatrix(out,
               Eigen::Translation3d(1.5, -2, 0.25) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  // The x axis turned onto +y: first column (0, 1, 0, 0).
  EXPECT_EQ(out, "(SLT 6.12323e-17 1 0 0 -1 6.12323e-17 0 0 0 0 1 0 1.5 -2 0.25 1)");
}

}  // namespace
}  // namespace roost::server
