// Hot reload: a running tree is replaced at the cycle boundary keeping commitment by name; a broken file is
// rejected with file and line while the old tree keeps running.
#include <gtest/gtest.h>

#include <filesystem>

#include "roost/behavior/live_tree.hpp"
#include "temp_file.hpp"
#include "toy_world.hpp"

namespace roost::behavior::toy {
namespace {

constexpr const char* kVersion1 = R"(<behaviors>
  <behavior name="root"><step><slot>
    <use ref="attack"/>
    <leaf name="defend" type="probe" label="defend"/>
  </slot></step></behavior>
  <behavior name="attack" sicc="true"><step><slot>
    <leaf name="kick" type="probe" label="kick" commit="true"/>
  </slot></step></behavior>
</behaviors>
)";

// Same names, a new candidate "pass" and a changed "defend"; "kick" keeps running.
constexpr const char* kVersion2 = R"(<behaviors>
  <behavior name="root"><step><slot>
    <use ref="attack"/>
    <leaf name="defend" type="probe" label="defend2"/>
    <leaf name="pass" type="probe" label="pass"/>
  </slot></step></behavior>
  <behavior name="attack" sicc="true"><step><slot>
    <leaf name="kick" type="probe" label="kick" commit="true"/>
  </slot></step></behavior>
</behaviors>
)";

class ReloadTest : public ::testing::Test {
 protected:
  ReloadTest() {
    registerToy(registry);
    context.bind(world);
  }

  Status tick(LiveTree& live) {
    world.ran.clear();
    const Status s = live.tick(context, now);
    now += 0.02;
    return s;
  }

  std::string ran() const { return world.ran.empty() ? std::string() : world.ran.front(); }

  TempDir dir;
  Registry registry;
  World world;
  Context context;
  double now = 0.0;
  std::vector<std::string> log;
};

TEST_F(ReloadTest, NothingHappensWhileTheFileIsUnchanged) {
  const std::string path = dir.write("tree.xml", kVersion1);
  LiveTree live(path, registry);
  ASSERT_NE(live.tree(), nullptr);
  for (int i = 0; i < 10; ++i)
    EXPECT_FALSE(live.reloadIfChanged().attempted);
}

TEST_F(ReloadTest, ASavedFileReplacesTheRunningTreeAndKeepsCommitment) {
  const std::string path = dir.write("tree.xml", kVersion1);
  LiveTree live(path, registry, {}, [&](const std::string& line) { log.push_back(line); });
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick(live);
  tick(live);
  ASSERT_TRUE(live.tree()->isCommitted("kick"));
  const Tree* before = live.tree();

  dir.write("tree.xml", kVersion2);
  const ReloadReport report = live.reloadIfChanged();
  ASSERT_TRUE(report.attempted);
  ASSERT_TRUE(report.swapped) << format(report.diagnostics);
  EXPECT_NE(live.tree(), before);
  EXPECT_EQ(report.added, (std::vector<std::string>{"pass"}));
  EXPECT_EQ(report.changed, (std::vector<std::string>{"defend", "root"}));
  EXPECT_TRUE(report.removed.empty());
  EXPECT_EQ(report.keptCommitted, (std::vector<std::string>{"attack", "kick"}));
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("behavior tree reloaded: root root; 1 added, 0 removed, 2 changed"),
            std::string::npos)
      << log.back();
  EXPECT_NE(log.back().find("still committed: attack, kick"), std::string::npos) << log.back();

  // kick stays committed: pass and defend are better but cannot cancel it, and kick is not entered again
  // as a new run by its parent (the leaf object is new, so it gets onEnter once).
  world.capability = {{"kick", 0.1}, {"defend2", 0.9}, {"pass", 0.95}};
  tick(live);
  EXPECT_EQ(ran(), "kick");
  EXPECT_TRUE(live.tree()->isCommitted("attack"));
  world.status["kick"] = Status::Success;
  tick(live);
  world.status.clear();
  tick(live);
  EXPECT_EQ(ran(), "pass");
}

TEST_F(ReloadTest, ABrokenFileIsRejectedAndTheOldTreeKeepsRunning) {
  const std::string path = dir.write("tree.xml", kVersion1);
  LiveTree live(path, registry, {}, [&](const std::string& line) { log.push_back(line); });
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick(live);
  const Tree* before = live.tree();

  std::string broken = kVersion2;
  const std::string good = "type=\"probe\" label=\"pass\"";
  broken.replace(broken.find(good), good.size(), "type=\"prob\" label=\"pass\"");
  dir.write("tree.xml", broken);
  ReloadReport report = live.reloadIfChanged();
  EXPECT_TRUE(report.attempted);
  EXPECT_FALSE(report.swapped);
  EXPECT_EQ(live.tree(), before);
  ASSERT_EQ(report.diagnostics.size(), 1u);
  EXPECT_EQ(report.diagnostics[0].file, path);
  EXPECT_EQ(report.diagnostics[0].line, 5);
  EXPECT_NE(report.diagnostics[0].message.find("unknown behavior type 'prob'"), std::string::npos);
  EXPECT_NE(log.back().find("not reloaded, the old tree keeps running"), std::string::npos) << log.back();
  EXPECT_NE(log.back().find(path + ":5: error:"), std::string::npos) << log.back();

  EXPECT_EQ(tick(live), Status::Running);
  EXPECT_EQ(ran(), "kick");
  EXPECT_FALSE(live.reloadIfChanged().attempted);  // rejected once; tried again only when saved again

  dir.write("tree.xml", std::string(kVersion1).substr(0, 60));  // a half-written save
  EXPECT_FALSE(live.reloadIfChanged().swapped);
  EXPECT_EQ(tick(live), Status::Running);

  dir.write("tree.xml", kVersion2);
  report = live.reloadIfChanged();
  EXPECT_TRUE(report.swapped) << format(report.diagnostics);
  EXPECT_TRUE(live.tree()->contains("pass"));
}

TEST_F(ReloadTest, RemovedBehaviorsLoseTheirCommitment) {
  const std::string path = dir.write("tree.xml", kVersion1);
  LiveTree live(path, registry);
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick(live);
  dir.write("tree.xml", R"(<behaviors><behavior name="root"><step><slot>
    <leaf name="defend" type="probe" label="defend"/></slot></step></behavior></behaviors>)");
  const ReloadReport report = live.reloadIfChanged();
  ASSERT_TRUE(report.swapped);
  EXPECT_EQ(report.removed, (std::vector<std::string>{"attack", "kick"}));
  EXPECT_EQ(report.droppedCommitted, (std::vector<std::string>{"attack", "kick"}));
  tick(live);
  EXPECT_EQ(ran(), "defend");
}

TEST_F(ReloadTest, AStepInProgressIsCarriedOver) {
  const std::string two = R"(<behaviors><behavior name="root">
    <step><slot><leaf name="one" type="probe" label="one"/></slot></step>
    <step><slot><leaf name="two" type="probe" label="two"/></slot></step></behavior></behaviors>)";
  const std::string path = dir.write("tree.xml", two);
  LiveTree live(path, registry);
  world.status["one"] = Status::Success;
  tick(live);
  tick(live);
  EXPECT_EQ(ran(), "two");
  std::string edited = two;
  edited.replace(edited.find("label=\"one\""), 11, "label=\"uno\"");
  dir.write("tree.xml", edited);
  ASSERT_TRUE(live.reloadIfChanged().swapped);
  tick(live);
  EXPECT_EQ(ran(), "two");  // still in step 2, not restarted at step 1
}

TEST_F(ReloadTest, AFileReplacedByRenameIsNoticed) {
  const std::string path = dir.write("tree.xml", kVersion1);
  LiveTree live(path, registry);
  const std::string other = dir.write("tree.xml.new", kVersion2);
  std::filesystem::rename(other, path);
  EXPECT_TRUE(live.reloadIfChanged().swapped);
}

TEST_F(ReloadTest, AMissingFileLoadsLaterWhenItAppears) {
  const std::string path = dir.file("later.xml");
  LiveTree live(path, registry);
  EXPECT_EQ(live.tree(), nullptr);
  ASSERT_FALSE(live.lastDiagnostics().empty());
  EXPECT_NE(live.lastDiagnostics()[0].str().find("cannot read the file"), std::string::npos);
  EXPECT_EQ(tick(live), Status::Failure);
  dir.write("later.xml", kVersion1);
  const ReloadReport report = live.reloadIfChanged();
  EXPECT_TRUE(report.swapped);
  EXPECT_EQ(report.added.size(), 4u);
  EXPECT_EQ(tick(live), Status::Running);
}

TEST(FileWatcherTest, NoticesContentSizeAndDeletion) {
  TempDir dir;
  const std::string path = dir.write("f.txt", "one");
  FileWatcher watcher(path);
  EXPECT_FALSE(watcher.changed());
  dir.write("f.txt", "three");
  EXPECT_TRUE(watcher.changed());
  EXPECT_FALSE(watcher.changed());
  std::filesystem::remove(path);
  EXPECT_TRUE(watcher.changed());
  EXPECT_FALSE(watcher.changed());
}

}  // namespace
}  // namespace roost::behavior::toy
