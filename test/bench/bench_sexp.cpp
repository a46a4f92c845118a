// Parsing the longest recorded server message (a full See + joints message) with roost::sexp, with sfsexp
// (the parser family rcssserver3d uses), and into a full roost::protocol::Perception.
// Run: build/bin/bench_sexp   (figures in docs/performance.md, section "sexp")
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "roost/protocol/perception_codec.hpp"
#include "roost/sexp/document.hpp"

#ifdef ROOST_HAVE_SFSEXP
#include <sfsexp/sexp.h>
#endif

namespace {

// The longest line of server_to_agent.txt.
const std::string& longestServerMessage() {
  static const std::string message = [] {
    const std::string path = std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt";
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::cerr << "cannot open " << path << "\n";
      std::exit(1);
    }
    std::string longest;
    for (std::string line; std::getline(in, line);) {
      if (line.size() > longest.size()) longest = line;
    }
    return longest;
  }();
  return message;
}

void BM_RoostSexp(benchmark::State& state) {
  const std::string& msg = longestServerMessage();
  roost::sexp::Document doc;
  for (auto _ : state) {
    const bool ok = doc.parse(msg);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(doc.nodeCount());
    if (!ok) state.SkipWithError(doc.error().describe().c_str());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * msg.size()));
  state.counters["nodes"] = static_cast<double>(doc.nodeCount());
  state.counters["msg_bytes"] = static_cast<double>(msg.size());
}
BENCHMARK(BM_RoostSexp);

#ifdef ROOST_HAVE_SFSEXP
// As rcssserver3d's SexpParser does it: one continuation, iparse_sexp until the message is used up.
void BM_Sfsexp(benchmark::State& state) {
  const std::string& msg = longestServerMessage();
  std::vector<char> buffer(msg.begin(), msg.end());
  buffer.push_back('\0');
  std::size_t expressions = 0;
  for (auto _ : state) {
    expressions = 0;
    pcont_t* cont = init_continuation(buffer.data());
    sexp_t* s = iparse_sexp(buffer.data(), msg.size(), cont);
    while (s != nullptr) {
      ++expressions;
      benchmark::DoNotOptimize(s);
      destroy_sexp(s);
      s = iparse_sexp(buffer.data(), msg.size(), cont);
    }
    destroy_continuation(cont);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * msg.size()));
  state.counters["top_level_exprs"] = static_cast<double>(expressions);
}
BENCHMARK(BM_Sfsexp);
#endif

// sexp parse plus conversion of every field into a Perception (numbers, names, vision objects).
void BM_PerceptionParse(benchmark::State& state) {
  const std::string& msg = longestServerMessage();
  roost::protocol::PerceptionParser parser;
  roost::protocol::Perception perception;
  for (auto _ : state) {
    const bool ok = parser.parse(msg, perception);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(perception);
    if (!ok) state.SkipWithError(parser.report().error->describe().c_str());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * msg.size()));
}
BENCHMARK(BM_PerceptionParse);

// Writing a Perception back in rcssserver3d's format.
void BM_PerceptionWrite(benchmark::State& state) {
  const std::string& msg = longestServerMessage();
  roost::protocol::PerceptionParser parser;
  roost::protocol::Perception perception;
  if (!parser.parse(msg, perception)) {
    state.SkipWithError("parse failed");
    return;
  }
  std::string out;
  for (auto _ : state) {
    out.clear();
    roost::protocol::writePerception(perception, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
BENCHMARK(BM_PerceptionWrite);

}  // namespace

BENCHMARK_MAIN();
