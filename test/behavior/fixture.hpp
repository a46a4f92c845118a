#pragma once
// A toy world, a registry with the toy leaves and a tree loaded from an XML string, ticked 20 ms apart.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "roost/behavior/loader.hpp"
#include "toy_world.hpp"

namespace roost::behavior::toy {

class TreeTest : public ::testing::Test {
 protected:
  TreeTest() {
    registerToy(registry);
    context.bind(world);
  }

  void load(const std::string& body, const std::string& root = {}) {
    LoadResult result = loadTreeString("<behaviors>" + body + "</behaviors>", "test.xml", registry, {root});
    ASSERT_TRUE(result.ok()) << result.errorText();
    tree = std::move(result.tree);
  }

  // One tick; `ran` lists what ran in it.
  Status tick() {
    world.ran.clear();
    const Status s = tree->tick(context, now, &trace);
    now += 0.02;
    return s;
  }

  std::string ran() const {
    std::string out;
    for (const std::string& label : world.ran)
      out += (out.empty() ? "" : " ") + label;
    return out;
  }

  Registry registry;
  World world;
  Context context;
  std::unique_ptr<Tree> tree;
  Trace trace;
  double now = 0.0;
};

}  // namespace roost::behavior::toy
