// Behavior engine costs: one tick of a 200-node tree (target: median <= 10 us), the same tick traced, and
// loading / hot-reloading a 200-node file. Figures: docs/performance.md, section "behavior".
// GCC 12 reports a false -Wrestrict inside std::string operator+ (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
// The counting operator new below pairs malloc with free; GCC 12 misreads that as a mismatch.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "roost/behavior/live_tree.hpp"
#include "roost/behavior/loader.hpp"

// Counts heap allocations so the benchmark can report how many one tick makes.
std::atomic<std::uint64_t> g_allocations{0};

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using namespace roost::behavior;

struct BenchWorld {
  std::uint64_t cycle = 0;
  double output = 0.0;  // what the leaves "request"
};

// A leaf with a fixed capability that writes a request, like a skill setting a motion target.
class Act final : public Leaf {
 public:
  double value = 0.5;
  double gain = 1.0;
  Capability capability(const Context& c, const Goal& g) const override {
    const double wobble = (c.get<const BenchWorld>().cycle % 64 < 32) ? 0.0 : 0.05;
    return {value + wobble * gain + 0.01 * g.arg("bias", 0.0), 0.9};
  }
  Status tick(Context& c, const Goal&) override {
    c.get<BenchWorld>().output += value;
    return Status::Running;
  }
};

void registerBench(Registry& r) {
  r.leaf<Act>("act")
      .param("value", &Act::value, Num().def(0.5).range(0, 1))
      .param("gain", &Act::gain, Num().def(1));
  r.predicate("rare", [](const Context& c) { return c.get<const BenchWorld>().cycle % 1000 == 999; });
  r.predicate("often", [](const Context& c) { return c.get<const BenchWorld>().cycle % 3 != 0; });
}

// 200 nodes: a priority (an emergency leaf, the play behavior, an idle leaf); play has one step of 4 slots,
// each with 7 composite candidates of 2 slots x 3 leaves (7 nodes each): 3 + 1 + 4*7*7 = 200.
std::string tree200() {
  std::string xml = "<behaviors root=\"top\">\n<priority name=\"top\">\n";
  xml += "  <leaf name=\"emergency\" type=\"act\" value=\"1\" when=\"rare\"/>\n  <use ref=\"play\"/>\n";
  xml += "  <leaf name=\"idle\" type=\"act\" value=\"0.1\"/>\n</priority>\n";
  xml += "<behavior name=\"play\"><step>\n";
  int leaf = 0;
  for (int slot = 0; slot < 4; ++slot) {
    xml += "  <slot hysteresis=\"0.02\"><arg name=\"bias\" value=\"" + std::to_string(slot) + "\"/>\n";
    for (int c = 0; c < 7; ++c) {
      const std::string name = "s" + std::to_string(slot) + "c" + std::to_string(c);
      xml += "    <behavior name=\"" + name + "\"" + (c % 3 == 0 ? " sicc=\"true\"" : "") + "><step>\n";
      for (int sub = 0; sub < 2; ++sub) {
        xml += "      <slot>";
        for (int l = 0; l < 3; ++l, ++leaf) {
          char value[16];
          std::snprintf(value, sizeof value, "%.3f", 0.2 + 0.6 * std::fmod(leaf * 0.618, 1.0));
          xml += std::string("<leaf type=\"act\" value=\"") + value + "\" gain=\"" + std::to_string(l - 1) +
                 "\"" + (l == 2 ? " when=\"often\"" : "") + (l == 0 && c % 2 == 0 ? " commit=\"true\"" : "") +
                 "/>";
        }
        xml += "</slot>\n";
      }
      xml += "    </step></behavior>\n";
    }
    xml += "  </slot>\n";
  }
  xml += "</step></behavior>\n</behaviors>\n";
  return xml;
}

struct Setup {
  Registry registry;
  std::string xml = tree200();
  std::string path = (std::filesystem::temp_directory_path() / "roost_bench_behavior_200.xml").string();
  Setup() {
    registerBench(registry);
    std::ofstream(path, std::ios::trunc) << xml;
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

std::unique_ptr<Tree> load200() {
  LoadResult r = loadTreeString(setup().xml, "bench.xml", setup().registry);
  if (!r.ok() || r.tree->nodeCount() != 200) {
    std::fprintf(stderr, "bench tree: %s (%zu nodes)\n", r.errorText().c_str(),
                 r.ok() ? r.tree->nodeCount() : 0);
    std::abort();
  }
  return std::move(r.tree);
}

void BM_Tick200(benchmark::State& state) {
  auto tree = load200();
  BenchWorld world;
  Context context;
  context.bind(world);
  const std::uint64_t before = g_allocations.load();
  for (auto _ : state) {
    ++world.cycle;
    benchmark::DoNotOptimize(tree->tick(context, world.cycle * 0.02));
  }
  state.counters["allocs_per_tick"] =
      static_cast<double>(g_allocations.load() - before) / static_cast<double>(state.iterations());
  benchmark::DoNotOptimize(world.output);
}
BENCHMARK(BM_Tick200);

void BM_Tick200Traced(benchmark::State& state) {
  auto tree = load200();
  BenchWorld world;
  Context context;
  context.bind(world);
  Trace trace;
  for (auto _ : state) {
    ++world.cycle;
    benchmark::DoNotOptimize(tree->tick(context, world.cycle * 0.02, &trace));
  }
  state.counters["entries"] = static_cast<double>(trace.entries.size());
}
BENCHMARK(BM_Tick200Traced);

void BM_Tick200TracedCompactLine(benchmark::State& state) {
  auto tree = load200();
  BenchWorld world;
  Context context;
  context.bind(world);
  Trace trace;
  for (auto _ : state) {
    ++world.cycle;
    tree->tick(context, world.cycle * 0.02, &trace);
    benchmark::DoNotOptimize(trace.compact());
  }
}
BENCHMARK(BM_Tick200TracedCompactLine);

void BM_Load200File(benchmark::State& state) {
  for (auto _ : state) {
    LoadResult r = loadTreeFile(setup().path, setup().registry);
    benchmark::DoNotOptimize(r.tree);
  }
}
BENCHMARK(BM_Load200File)->Unit(benchmark::kMicrosecond);

void BM_HotReload200(benchmark::State& state) {
  LiveTree live(setup().path, setup().registry);
  BenchWorld world;
  Context context;
  context.bind(world);
  live.tick(context, 0.0);
  for (auto _ : state) {
    ReloadReport report = live.reload();  // load, validate, diff, carry state over, swap
    benchmark::DoNotOptimize(report.swapped);
  }
}
BENCHMARK(BM_HotReload200)->Unit(benchmark::kMicrosecond);

void BM_ReloadIfChangedUnchanged(benchmark::State& state) {
  LiveTree live(setup().path, setup().registry);
  for (auto _ : state)
    benchmark::DoNotOptimize(live.reloadIfChanged().attempted);
}
BENCHMARK(BM_ReloadIfChangedUnchanged);

}  // namespace

BENCHMARK_MAIN();
