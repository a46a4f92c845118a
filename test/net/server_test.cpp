#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "roost/net/connection.hpp"
#include "roost/net/server.hpp"

#include "net_test_support.hpp"

namespace roost::net {
namespace {

using namespace std::chrono_literals;

using test::kPatience;
using test::rawHeader;

// Everything the server reported, accumulated over several polls.
struct Log {
  std::vector<ConnectionId> accepted;
  std::map<ConnectionId, std::vector<std::string>> frames;
  std::map<ConnectionId, std::string> closed;
  std::vector<std::string> errors;
  int closedReports = 0;

  void add(const PollEvents& ev) {
    for (ConnectionId id : ev.accepted)
      accepted.push_back(id);
    for (const IncomingFrame& f : ev.frames)
      frames[f.id].push_back(f.payload);
    for (const ClosedConnection& c : ev.closed) {
      closed[c.id] = c.reason;
      ++closedReports;
    }
    for (const std::string& e : ev.errors)
      errors.push_back(e);
  }
};

// Polls until `done` holds; fails the test if it never does.
void pollUntil(Server& server, Log& log, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + kPatience;
  while (!done()) {
    ASSERT_LT(std::chrono::steady_clock::now(), end) << "the expected events never came";
    log.add(server.poll(50ms));
  }
}

struct Fixture : ::testing::Test {
  void start(ServerOptions options = {}) {
    server = Server(options);
    auto l = server.listen("127.0.0.1", 0);
    ASSERT_TRUE(l) << l.error();
    ASSERT_EQ(*l, 0u);
    ASSERT_NE(server.port(), 0);
  }
  // A connected client and the id the server gave it.
  std::pair<Connection, ConnectionId> join() {
    auto c = Connection::connect("127.0.0.1", server.port(), kPatience);
    EXPECT_TRUE(c) << c.error();
    const std::size_t before = log.accepted.size();
    pollUntil(server, log, [&] { return log.accepted.size() > before; });
    return {std::move(*c), log.accepted.back()};
  }

  Server server;
  Log log;
};

TEST_F(Fixture, AcceptsReceivesAndSends) {
  start();
  auto [client, id] = join();
  EXPECT_TRUE(server.isOpen(id));
  EXPECT_EQ(server.listenerOf(id), 0u);
  EXPECT_EQ(server.peer(id).rfind("127.0.0.1:", 0), 0u) << server.peer(id);
  ASSERT_TRUE(client.sendFrame("(scene rsg/agent/nao/nao.rsg)(syn)"));
  ASSERT_TRUE(client.sendFrame("(init (unum 1)(teamname A))(syn)"));
  pollUntil(server, log, [&] { return log.frames[id].size() == 2; });
  EXPECT_EQ(log.frames[id][0], "(scene rsg/agent/nao/nao.rsg)(syn)");
  EXPECT_EQ(log.frames[id][1], "(init (unum 1)(teamname A))(syn)");
  ASSERT_TRUE(server.send(id, "(time (now 0.00))"));
  Received r = client.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(time (now 0.00))");
}

TEST_F(Fixture, PollWithZeroTimeoutReturnsAtOnceWithNothing) {
  start();
  EXPECT_TRUE(server.poll(0ms).empty());
}

TEST(Server, WithNothingToServePollReturnsInsteadOfHanging) {
  Server server;
  EXPECT_TRUE(server.poll(kNoTimeout).empty());
  EXPECT_FALSE(server.send(1, "(x)"));
  EXPECT_FALSE(server.close(1, "no such connection"));
}

TEST_F(Fixture, ASignalEndsAnUnboundedPollSoTheLoopCanSeeItsFlag) {
  start();
  struct sigaction action {};
  action.sa_handler = [](int) {};
  struct sigaction previous {};
  ASSERT_EQ(::sigaction(SIGUSR1, &action, &previous), 0);
  std::atomic<bool> returned{false};
  const pthread_t self = ::pthread_self();
  std::thread signaller([&] {
    while (!returned) {
      ::pthread_kill(self, SIGUSR1);
      std::this_thread::sleep_for(10ms);
    }
  });
  const bool empty = server.poll(kNoTimeout).empty();
  returned = true;
  signaller.join();
  ::sigaction(SIGUSR1, &previous, nullptr);
  EXPECT_TRUE(empty);
}

TEST_F(Fixture, IdsAreStableAndNeverReused) {
  start();
  auto [a, idA] = join();
  auto [b, idB] = join();
  EXPECT_NE(idA, idB);
  a.close();
  pollUntil(server, log, [&] { return log.closed.count(idA) == 1; });
  auto [c, idC] = join();
  EXPECT_NE(idC, idA);
  EXPECT_NE(idC, idB);
  EXPECT_EQ(server.connectionCount(), 2u);
  EXPECT_EQ(server.connectionIds(), (std::vector<ConnectionId>{idB, idC}));
}

TEST_F(Fixture, CleanDisconnectIsReported) {
  start();
  auto [client, id] = join();
  ASSERT_TRUE(client.sendFrame("(last words)"));
  client.close();
  pollUntil(server, log, [&] { return log.closed.count(id) == 1; });
  ASSERT_EQ(log.frames[id].size(), 1u);
  EXPECT_EQ(log.frames[id][0], "(last words)");
  EXPECT_EQ(log.closed[id], "peer closed");
  EXPECT_FALSE(server.isOpen(id));
  EXPECT_FALSE(server.send(id, "(x)"));
}

TEST_F(Fixture, ClientThatDisconnectsMidFrameIsReportedWithHowFarItGot) {
  start();
  auto [client, id] = join();
  ASSERT_TRUE(client.sendBytes(rawHeader(500) + std::string(123, 'x')));
  client.close();
  pollUntil(server, log, [&] { return log.closed.count(id) == 1; });
  EXPECT_EQ(log.closed[id], "peer closed after 123 of 500 payload bytes");
}

TEST_F(Fixture, ClientThatVanishesWithAResetIsReported) {
  start();
  auto [client, id] = join();
  ASSERT_TRUE(client.sendBytes(rawHeader(500).substr(0, 2)));
  const linger hard{1, 0};  // close() sends RST instead of FIN
  ASSERT_EQ(::setsockopt(client.fd(), SOL_SOCKET, SO_LINGER, &hard, sizeof hard), 0);
  client.close();
  pollUntil(server, log, [&] { return log.closed.count(id) == 1; });
  EXPECT_EQ(log.closed[id], "connection reset by peer after 2 of 4 header bytes");
}

TEST_F(Fixture, GarbageClosesOnlyThatClient) {
  start();
  auto [good, goodId] = join();
  auto [bad, badId] = join();
  ASSERT_TRUE(bad.sendBytes("(scene rsg/agent/nao/nao.rsg)"));  // no length prefix
  ASSERT_TRUE(good.sendFrame("(syn)"));
  pollUntil(server, log, [&] { return log.closed.count(badId) == 1 && log.frames[goodId].size() == 1; });
  EXPECT_NE(log.closed[badId].find("protocol error: frame length 678650725"), std::string::npos)
      << log.closed[badId];
  EXPECT_TRUE(log.frames[badId].empty());
  EXPECT_TRUE(server.isOpen(goodId));
  ASSERT_TRUE(server.send(goodId, "(ok)"));
  Received r = good.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(ok)");
  // The server closed the bad client's socket.
  r = bad.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
}

TEST_F(Fixture, OversizedAndNegativeLengthsCloseWithReason) {
  ServerOptions options;
  options.maxFrameSize = 64 * 1024;
  start(options);
  auto [big, bigId] = join();
  auto [negative, negId] = join();
  ASSERT_TRUE(big.sendBytes(rawHeader(64 * 1024 + 1)));
  ASSERT_TRUE(negative.sendBytes(rawHeader(0xfffffff0u) + "abc"));
  pollUntil(server, log, [&] { return log.closed.count(bigId) == 1 && log.closed.count(negId) == 1; });
  EXPECT_NE(log.closed[bigId].find("frame length 65537 at stream offset 0 exceeds the maximum of 65536"),
            std::string::npos)
      << log.closed[bigId];
  EXPECT_NE(log.closed[negId].find("frame length 4294967280 (negative"), std::string::npos)
      << log.closed[negId];
}

TEST_F(Fixture, SilentAndHalfFrameClientsDoNotStallOthers) {
  start();
  auto [silent, silentId] = join();
  auto [half, halfId] = join();
  ASSERT_TRUE(half.sendBytes(rawHeader(1000) + "(only the beginning"));
  auto [agent, agentId] = join();
  for (int cycle = 0; cycle < 50; ++cycle) {
    const std::string msg = "(syn " + std::to_string(cycle) + ")";
    ASSERT_TRUE(agent.sendFrame(msg));
    pollUntil(server, log, [&] { return log.frames[agentId].size() == static_cast<std::size_t>(cycle) + 1; });
    EXPECT_EQ(log.frames[agentId].back(), msg);
    ASSERT_TRUE(server.send(agentId, "(time " + std::to_string(cycle) + ")"));
    ASSERT_TRUE(server.send(silentId, "(time " + std::to_string(cycle) + ")"));
    Received r = agent.receiveFrame(kPatience);
    ASSERT_TRUE(r) << r.reason;
    EXPECT_EQ(r.payload, "(time " + std::to_string(cycle) + ")");
  }
  EXPECT_TRUE(server.isOpen(silentId));
  EXPECT_TRUE(server.isOpen(halfId));
  EXPECT_TRUE(log.closed.empty());
  EXPECT_TRUE(log.frames[halfId].empty());
}

TEST_F(Fixture, LargeFramesBothWaysAcrossPartialWrites) {
  ServerOptions options;
  options.maxQueuedBytes = 64u << 20;
  start(options);
  auto [client, id] = join();
  std::string payload(200 * 1024, ' ');
  for (std::size_t k = 0; k < payload.size(); ++k)
    payload[k] = static_cast<char>('A' + k % 23);
  // Server to client: queue frames while the client is not reading until the kernel has taken all it will,
  // so the rest must go out in pieces during poll().
  int toClient = 0;
  while (server.queuedBytes(id) == 0 && toClient < 200) {
    ASSERT_TRUE(server.send(id, payload));
    ++toClient;
  }
  ASSERT_GT(server.queuedBytes(id), 0u) << "the kernel took " << toClient << " frames without a reader";
  constexpr int kToServer = 10;  // 2 MB, more than the socket buffers take while the server is not polling
  std::atomic<bool> sent{false};
  std::vector<std::string> received;
  std::thread peer([&] {
    for (int i = 0; i < kToServer; ++i)
      EXPECT_TRUE(client.sendFrame(payload, kPatience));
    sent = true;
    for (int i = 0; i < toClient; ++i) {
      Received r = client.receiveFrame(kPatience);
      if (!r) break;
      received.push_back(std::move(r.payload));
    }
  });
  pollUntil(server, log, [&] { return log.frames[id].size() == kToServer && server.queuedBytes(id) == 0; });
  peer.join();
  EXPECT_TRUE(sent);
  for (const std::string& f : log.frames[id])
    EXPECT_TRUE(f == payload);
  ASSERT_EQ(received.size(), static_cast<std::size_t>(toClient));
  for (const std::string& f : received)
    EXPECT_TRUE(f == payload);
}

TEST_F(Fixture, ClientThatDoesNotReadIsDroppedWhenItsQueueOverflows) {
  ServerOptions options;
  options.maxQueuedBytes = 256 * 1024;
  start(options);
  auto [lazy, lazyId] = join();
  auto [agent, agentId] = join();
  const std::string payload(32 * 1024, 's');
  bool accepted = true;
  int sent = 0;
  for (; sent < 10000 && accepted; ++sent) {
    accepted = server.send(lazyId, payload);
    log.add(server.poll(0ms));
  }
  EXPECT_FALSE(accepted) << "the queue never overflowed after " << sent << " frames";
  pollUntil(server, log, [&] { return log.closed.count(lazyId) == 1; });
  EXPECT_NE(log.closed[lazyId].find("send queue overflow"), std::string::npos) << log.closed[lazyId];
  EXPECT_NE(log.closed[lazyId].find("limit of 262144"), std::string::npos) << log.closed[lazyId];
  EXPECT_FALSE(server.isOpen(lazyId));
  // The others go on.
  ASSERT_TRUE(agent.sendFrame("(syn)"));
  pollUntil(server, log, [&] { return log.frames[agentId].size() == 1; });
  ASSERT_TRUE(server.send(agentId, "(still here)"));
  Received r = agent.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(still here)");
}

TEST_F(Fixture, CloseByIdIsReportedOnceWithTheGivenReason) {
  start();
  auto [client, id] = join();
  EXPECT_TRUE(server.close(id, "twelfth player of team A"));
  EXPECT_FALSE(server.close(id, "again"));
  EXPECT_FALSE(server.isOpen(id));
  pollUntil(server, log, [&] { return log.closed.count(id) == 1; });
  EXPECT_EQ(log.closed[id], "twelfth player of team A");
  log.add(server.poll(0ms));
  EXPECT_EQ(log.closedReports, 1);
  Received r = client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
}

TEST_F(Fixture, FlushThenCloseAllDeliversQueuedFrames) {
  start();
  auto [a, idA] = join();
  auto [b, idB] = join();
  ASSERT_TRUE(server.send(idA, "(bye a)"));
  ASSERT_TRUE(server.send(idB, "(bye b)"));
  EXPECT_TRUE(server.flush(kPatience));
  server.closeAll("server shutting down");
  log.add(server.poll(0ms));
  EXPECT_EQ(log.closed[idA], "server shutting down");
  EXPECT_EQ(log.closed[idB], "server shutting down");
  Received r = a.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(bye a)");
  EXPECT_EQ(a.receiveFrame(kPatience).status, Status::kClosed);
  r = b.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(bye b)");
}

TEST_F(Fixture, ConnectionsBeyondTheMaximumAreRefused) {
  ServerOptions options;
  options.maxConnections = 2;
  start(options);
  auto [a, idA] = join();
  auto [b, idB] = join();
  auto c = Connection::connect("127.0.0.1", server.port(), kPatience);
  ASSERT_TRUE(c) << c.error();  // the kernel completes the handshake; the server then closes it
  pollUntil(server, log, [&] { return !log.errors.empty(); });
  EXPECT_NE(log.errors[0].find("already 2 connections"), std::string::npos) << log.errors[0];
  EXPECT_EQ(c->receiveFrame(kPatience).status, Status::kClosed);
  EXPECT_EQ(server.connectionCount(), 2u);
}

TEST_F(Fixture, IdleClientsAreClosedWhenAnIdleTimeoutIsSet) {
  ServerOptions options;
  options.idleTimeout = 100ms;
  start(options);
  auto [idle, idleId] = join();
  pollUntil(server, log, [&] { return log.closed.count(idleId) == 1; });
  EXPECT_NE(log.closed[idleId].find("idle"), std::string::npos) << log.closed[idleId];
}

TEST_F(Fixture, TwoListenersAreServedByOnePoll) {
  start();
  auto monitor = server.listen("127.0.0.1", 0);
  ASSERT_TRUE(monitor) << monitor.error();
  ASSERT_EQ(*monitor, 1u);
  auto m = Connection::connect("127.0.0.1", server.port(1), kPatience);
  ASSERT_TRUE(m) << m.error();
  pollUntil(server, log, [&] { return log.accepted.size() == 1; });
  EXPECT_EQ(server.listenerOf(log.accepted[0]), 1u);
  auto [agent, agentId] = join();
  EXPECT_EQ(server.listenerOf(agentId), 0u);
}

TEST_F(Fixture, TwentyTwoAgentsInLockStep) {
  start();
  std::vector<std::pair<Connection, ConnectionId>> agents;
  for (int i = 0; i < 22; ++i)
    agents.push_back(join());
  for (int cycle = 0; cycle < 100; ++cycle) {
    for (auto& [c, id] : agents)
      ASSERT_TRUE(c.sendFrame("(syn)"));
    std::size_t frames = 0;
    pollUntil(server, log, [&] {
      frames = 0;
      for (auto& [c, id] : agents)
        frames += log.frames[id].size();
      return frames == 22u * static_cast<std::size_t>(cycle + 1);
    });
    const std::string perception = "(time (now " + std::to_string(cycle) + "))";
    for (auto& [c, id] : agents)
      ASSERT_TRUE(server.send(id, perception));
    for (auto& [c, id] : agents) {
      Received r = c.receiveFrame(kPatience);
      ASSERT_TRUE(r) << r.reason;
      EXPECT_EQ(r.payload, perception);
    }
  }
  EXPECT_TRUE(log.closed.empty());
}

TEST_F(Fixture, ManyRogueClientsAtOnce) {
  start();
  auto [agent, agentId] = join();
  std::vector<Connection> rogues;
  for (int i = 0; i < 20; ++i) {
    auto c = Connection::connect("127.0.0.1", server.port(), kPatience);
    ASSERT_TRUE(c) << c.error();
    switch (i % 4) {
      case 0:
        ASSERT_TRUE(c->sendBytes("GET / HTTP/1.0\r\n\r\n"));
        break;
      case 1:
        ASSERT_TRUE(c->sendBytes(rawHeader(0x7fffffffu)));
        break;
      case 2:
        ASSERT_TRUE(c->sendBytes(rawHeader(40) + "(half"));
        break;
      case 3:
        c->close();
        break;
    }
    rogues.push_back(std::move(*c));
  }
  for (int cycle = 0; cycle < 20; ++cycle) {
    ASSERT_TRUE(agent.sendFrame("(syn)"));
    pollUntil(server, log, [&] { return log.frames[agentId].size() == static_cast<std::size_t>(cycle) + 1; });
  }
  pollUntil(server, log, [&] { return log.accepted.size() == 21 && log.closed.size() == 15; });
  EXPECT_TRUE(server.isOpen(agentId));
  EXPECT_EQ(server.connectionCount(), 6u);  // the agent and the five half-frame clients
}

}  // namespace
}  // namespace roost::net
