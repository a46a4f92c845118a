// The example trees in conf/behaviors/ load with the toy registry and play as documented.
#include <gtest/gtest.h>

#include <filesystem>

#include "roost/behavior/loader.hpp"
#include "toy_world.hpp"

namespace roost::behavior::toy {
namespace {

const std::string kDir = std::string(ROOST_SOURCE_DIR) + "/conf/behaviors/";

// The soccer trees (player.xml ...) need the skills' leaves: test/skills and test/agent load those.
TEST(ExamplesTest, EveryToyExampleLoadsWithoutErrors) {
  Registry registry;
  registerToy(registry);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".xml" || name.rfind("toy_", 0) != 0) continue;
    ++files;
    LoadResult r = loadTreeFile(entry.path().string(), registry);
    EXPECT_TRUE(r.ok()) << r.errorText();
    for (const Diagnostic& d : r.diagnostics)
      EXPECT_NE(d.message.find("is not reachable"), std::string::npos) << d.str();
  }
  EXPECT_GE(files, 1);
}

TEST(ExamplesTest, PatrolWalksOutAndBackAndTheAlarmPreemptsIt) {
  Registry registry;
  registerToy(registry);
  LoadResult r = loadTreeFile(kDir + "toy_patrol.xml", registry);
  ASSERT_TRUE(r.ok()) << r.errorText();
  World world;
  Context context;
  context.bind(world);
  double now = 0.0;
  double furthest = 0.0;
  Trace trace;
  for (int i = 0; i < 300; ++i, now += 0.02) {
    r.tree->tick(context, now, &trace);
    furthest = std::max(furthest, world.x);
  }
  EXPECT_NEAR(furthest, 3.0, 0.06);
  EXPECT_LT(world.x, 2.9);  // on the way back
  world.flags["a"] = true;
  world.ran.clear();
  r.tree->tick(context, now, &trace);
  EXPECT_EQ(world.ran, (std::vector<std::string>{"alarm"}));
  EXPECT_NE(trace.changes().find("alarm preempted rounds"), std::string::npos) << trace.changes();
}

TEST(ExamplesTest, GuardIsTheSecondRoot) {
  Registry registry;
  registerToy(registry);
  LoadResult r = loadTreeFile(kDir + "toy_patrol.xml", registry, {"guard"});
  ASSERT_TRUE(r.ok()) << r.errorText();
  World world;
  Context context;
  context.bind(world);
  for (int i = 0; i < 100; ++i)
    r.tree->tick(context, i * 0.02);
  EXPECT_NEAR(world.x, -1.0, 0.06);
}

}  // namespace
}  // namespace roost::behavior::toy
