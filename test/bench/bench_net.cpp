// net: frame decoding throughput and the cost of one message exchange on loopback, as the agent and the
// server do it every 20 ms cycle.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "roost/net/connection.hpp"
#include "roost/net/frame.hpp"
#include "roost/net/server.hpp"

namespace {

using namespace std::chrono_literals;

// About the size of a perception message with See (a few KB).
std::string perceptionSizedPayload() {
  std::string s;
  while (s.size() < 3000)
    s += "(HJ (n llj3) (ax -12.34))(See (B (pol 3.21 -10.52 -24.80)))";
  return s;
}

void BM_DecodeStream(benchmark::State& state) {
  const std::string payload(static_cast<std::size_t>(state.range(0)), 'x');
  std::string stream;
  for (int i = 0; i < 64; ++i)
    roost::net::appendFrame(stream, payload);
  const std::size_t chunk = static_cast<std::size_t>(state.range(1));
  roost::net::FrameDecoder decoder;
  std::size_t frames = 0;
  for (auto _ : state) {
    for (std::size_t off = 0; off < stream.size(); off += chunk) {
      decoder.feed(std::string_view(stream).substr(off, chunk));
      while (auto f = decoder.pop()) {
        benchmark::DoNotOptimize(f->data());
        ++frames;
      }
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["frames"] = static_cast<double>(frames);
}
// payload size, read chunk size
BENCHMARK(BM_DecodeStream)->Args({3000, 65536})->Args({3000, 1500})->Args({200 * 1024, 65536});

void BM_EncodeFrame(benchmark::State& state) {
  const std::string payload = perceptionSizedPayload();
  std::string buffer;
  for (auto _ : state) {
    roost::net::encodeFrame(buffer, payload);
    benchmark::DoNotOptimize(buffer.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * payload.size()));
}
BENCHMARK(BM_EncodeFrame);

// One agent cycle on loopback: client sends its action, the server polls it in, answers with a
// perception-sized frame, the client receives it.
void BM_LoopbackExchange(benchmark::State& state) {
  roost::net::Server server;
  auto listener = server.listen("127.0.0.1", 0);
  if (!listener) {
    state.SkipWithError(listener.error().c_str());
    return;
  }
  auto client = roost::net::Connection::connect("127.0.0.1", server.port(), 5s);
  if (!client) {
    state.SkipWithError(client.error().c_str());
    return;
  }
  roost::net::ConnectionId id = 0;
  while (id == 0) {
    const auto& ev = server.poll(100ms);
    if (!ev.accepted.empty()) id = ev.accepted.front();
  }
  const std::string action = "(he1 0.1)(he2 0.2)(lle1 0.0)(lle2 0.0)(lle3 0.5)(lle4 -1.0)(syn)";
  const std::string perception = perceptionSizedPayload();
  for (auto _ : state) {
    client->sendFrame(action);
    bool got = false;
    while (!got) {
      const auto& ev = server.poll(1000ms);
      got = !ev.frames.empty();
      if (!ev.closed.empty()) {
        state.SkipWithError("connection closed");
        return;
      }
    }
    server.send(id, perception);
    auto r = client->receiveFrame(1000ms);
    if (!r) {
      state.SkipWithError(r.reason.c_str());
      return;
    }
    benchmark::DoNotOptimize(r.payload.data());
  }
}
BENCHMARK(BM_LoopbackExchange)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
