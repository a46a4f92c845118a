// Fuzz target for the behavior XML loader: any bytes must give a tree or diagnostics, never a crash; a tree
// that loads is ticked and described too.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "../behavior/toy_world.hpp"
#include "roost/behavior/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace roost::behavior;
  static const Registry* registry = [] {
    auto* r = new Registry();
    toy::registerToy(*r);
    return r;
  }();
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  LoadResult result = loadTreeString(xml, "fuzz.xml", *registry);
  if (!result.ok()) return 0;
  toy::World world;
  Context context;
  context.bind(world);
  Trace trace;
  for (int i = 0; i < 4; ++i) {
    world.flags["a"] = (i & 1) != 0;
    result.tree->tick(context, i * 0.02, &trace);
    (void)trace.compact();
    (void)trace.tree();
  }
  (void)result.tree->describe();
  return 0;
}
