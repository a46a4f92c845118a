#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "roost/net/connection.hpp"
#include "roost/net/listener.hpp"

#include "net_test_support.hpp"

namespace roost::net {
namespace {

using namespace std::chrono_literals;

using test::kPatience;
using test::rawHeader;

struct Pair {
  Listener listener;
  Connection client;
  Connection server;
};

Pair connectPair(std::size_t maxFrameSize = kDefaultMaxFrameSize) {
  auto listener = Listener::open("127.0.0.1", 0);
  EXPECT_TRUE(listener) << listener.error();
  auto client = Connection::connect("127.0.0.1", listener->port(), kPatience, maxFrameSize);
  EXPECT_TRUE(client) << client.error();
  auto server = listener->accept(kPatience, maxFrameSize);
  EXPECT_TRUE(server) << server.error();
  return Pair{std::move(*listener), std::move(*client), std::move(*server)};
}

TEST(Listener, EphemeralPortIsReadBack) {
  auto listener = Listener::open("127.0.0.1", 0);
  ASSERT_TRUE(listener) << listener.error();
  EXPECT_NE(listener->port(), 0);
  EXPECT_EQ(listener->name(), "127.0.0.1:" + std::to_string(listener->port()));
}

TEST(Listener, AnyAddressAcceptsLoopbackClients) {
  auto listener = Listener::open("", 0);
  ASSERT_TRUE(listener) << listener.error();
  EXPECT_EQ(listener->name(), "0.0.0.0:" + std::to_string(listener->port()));
  auto client = Connection::connect("localhost", listener->port(), kPatience);
  ASSERT_TRUE(client) << client.error();
  auto server = listener->accept(kPatience);
  ASSERT_TRUE(server) << server.error();
  EXPECT_EQ(server->peer().rfind("127.0.0.1:", 0), 0u) << server->peer();
}

TEST(Listener, PortInUseIsAClearError) {
  auto first = Listener::open("127.0.0.1", 0);
  ASSERT_TRUE(first) << first.error();
  auto second = Listener::open("127.0.0.1", first->port());
  ASSERT_FALSE(second);
  EXPECT_EQ(second.status(), Status::kError);
  EXPECT_NE(second.error().find("in use"), std::string::npos) << second.error();
}

TEST(Listener, UnresolvableHostIsAClearError) {
  auto l = Listener::open("no such host.invalid", 0);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().find("cannot resolve 'no such host.invalid'"), std::string::npos) << l.error();
}

TEST(Listener, AcceptTimesOutWhenNobodyConnects) {
  auto listener = Listener::open("127.0.0.1", 0);
  ASSERT_TRUE(listener);
  auto c = listener->accept(0ms);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.status(), Status::kTimeout);
}

TEST(Listener, Ipv6LoopbackWorksWhereTheHostHasIt) {
  auto listener = Listener::open("::1", 0);
  if (!listener) GTEST_SKIP() << "no IPv6 loopback here: " << listener.error();
  EXPECT_EQ(listener->name(), "[::1]:" + std::to_string(listener->port()));
  auto client = Connection::connect("::1", listener->port(), kPatience);
  ASSERT_TRUE(client) << client.error();
  auto server = listener->accept(kPatience);
  ASSERT_TRUE(server) << server.error();
  ASSERT_TRUE(client->sendFrame("(syn)"));
  Received r = server->receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(syn)");
}

TEST(Connection, DefaultConstructedIsClosed) {
  Connection c;
  EXPECT_FALSE(c.isOpen());
  EXPECT_EQ(c.receiveFrame(0ms).status, Status::kClosed);
  EXPECT_EQ(c.sendFrame("(syn)").status, Status::kClosed);
}

TEST(Connection, FramesRoundTripBothWays) {
  Pair p = connectPair();
  ASSERT_TRUE(p.client.sendFrame("(scene rsg/agent/nao/nao.rsg)"));
  ASSERT_TRUE(p.client.sendFrame(""));
  Received r = p.server.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(scene rsg/agent/nao/nao.rsg)");
  r = p.server.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "");
  ASSERT_TRUE(p.server.sendFrame("(time (now 0.02))"));
  r = p.client.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(time (now 0.02))");
}

TEST(Connection, ManyFramesInOneWriteAreReturnedOneByOne) {
  Pair p = connectPair();
  std::string burst;
  for (int i = 0; i < 50; ++i)
    appendFrame(burst, "(m " + std::to_string(i) + ")");
  ASSERT_TRUE(p.server.sendBytes(burst));
  for (int i = 0; i < 50; ++i) {
    Received r = p.client.receiveFrame(kPatience);
    ASSERT_TRUE(r) << r.reason;
    EXPECT_EQ(r.payload, "(m " + std::to_string(i) + ")");
  }
  EXPECT_FALSE(p.client.hasBufferedFrame());
}

TEST(Connection, FrameSentInSingleBytesIsReassembled) {
  Pair p = connectPair();
  std::string bytes;
  encodeFrame(bytes, "(init (unum 7)(teamname Roost))");
  for (char c : bytes)
    ASSERT_TRUE(p.client.sendBytes(std::string_view(&c, 1)));
  Received r = p.server.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(init (unum 7)(teamname Roost))");
}

TEST(Connection, ReceiveTimesOutWhenNothingArrives) {
  Pair p = connectPair();
  Received r = p.client.receiveFrame(0ms);
  EXPECT_EQ(r.status, Status::kTimeout);
  r = p.client.receiveFrame(20ms);
  EXPECT_EQ(r.status, Status::kTimeout);
  EXPECT_TRUE(p.client.isOpen());
  // Still usable afterwards.
  ASSERT_TRUE(p.server.sendFrame("(late)"));
  r = p.client.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(late)");
}

TEST(Connection, LargeFramesSurvivePartialWritesAndReads) {
  Pair p = connectPair();
  std::vector<std::string> payloads;
  for (int i = 0; i < 5; ++i) {
    std::string s(200 * 1024 + static_cast<std::size_t>(i), ' ');
    for (std::size_t k = 0; k < s.size(); ++k)
      s[k] = static_cast<char>('a' + (k * 7 + static_cast<std::size_t>(i)) % 26);
    payloads.push_back(std::move(s));
  }
  // 1 MB in total is more than the socket buffers hold while nobody reads, so the sender must wait.
  std::thread sender([&] {
    for (const auto& s : payloads)
      EXPECT_TRUE(p.client.sendFrame(s, kPatience));
  });
  for (const auto& expected : payloads) {
    Received r = p.server.receiveFrame(kPatience);
    ASSERT_TRUE(r) << r.reason;
    EXPECT_EQ(r.payload.size(), expected.size());
    EXPECT_TRUE(r.payload == expected);
  }
  sender.join();
}

TEST(Connection, PeerClosedIsReported) {
  Pair p = connectPair();
  ASSERT_TRUE(p.server.sendFrame("(bye)"));
  p.server.close();
  Received r = p.client.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(bye)");
  r = p.client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
  EXPECT_EQ(r.reason, "peer closed");
  EXPECT_FALSE(p.client.isOpen());
  // And it stays that way.
  r = p.client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
  EXPECT_EQ(p.client.sendFrame("(x)").status, Status::kClosed);
}

TEST(Connection, PeerClosedMidFrameSaysHowFarItGot) {
  Pair p = connectPair();
  ASSERT_TRUE(p.server.sendBytes(rawHeader(100) + std::string(10, 'x')));
  p.server.close();
  Received r = p.client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
  EXPECT_EQ(r.reason, "peer closed after 10 of 100 payload bytes");
}

TEST(Connection, PeerClosedMidHeaderSaysHowFarItGot) {
  Pair p = connectPair();
  ASSERT_TRUE(p.server.sendBytes(rawHeader(100).substr(0, 3)));
  p.server.close();
  Received r = p.client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kClosed);
  EXPECT_EQ(r.reason, "peer closed after 3 of 4 header bytes");
}

TEST(Connection, OversizedLengthFromPeerClosesWithReason) {
  Pair p = connectPair(1024);
  std::string bytes;
  encodeFrame(bytes, "(fine)");
  bytes += rawHeader(0x80000000u);
  ASSERT_TRUE(p.server.sendBytes(bytes));
  Received r = p.client.receiveFrame(kPatience);
  ASSERT_TRUE(r) << r.reason;
  EXPECT_EQ(r.payload, "(fine)");
  r = p.client.receiveFrame(kPatience);
  EXPECT_EQ(r.status, Status::kError);
  EXPECT_NE(r.reason.find("frame length 2147483648"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("maximum of 1024"), std::string::npos) << r.reason;
  EXPECT_FALSE(p.client.isOpen());
}

TEST(Connection, SendingToAVanishedPeerFailsWithoutSigpipe) {
  Pair p = connectPair();
  p.server.close();
  // The first sends may still be buffered; once the RST is back, sending must fail, not kill the process.
  Outcome o;
  const std::string payload(64 * 1024, 'z');
  for (int i = 0; i < 1000 && o.ok(); ++i)
    o = p.client.sendFrame(payload, kPatience);
  EXPECT_EQ(o.status, Status::kClosed) << o.reason;
  EXPECT_NE(o.reason.find("peer closed"), std::string::npos) << o.reason;
}

TEST(Connection, SendTimesOutWhenThePeerDoesNotRead) {
  Pair p = connectPair();
  const std::string payload(256 * 1024, 'q');
  Outcome o;
  for (int i = 0; i < 1000 && o.ok(); ++i)
    o = p.client.sendFrame(payload, 50ms);
  EXPECT_EQ(o.status, Status::kTimeout) << o.reason;
  EXPECT_NE(o.reason.find("not reading"), std::string::npos) << o.reason;
}

TEST(Connection, ConnectToAClosedPortIsRefused) {
  std::uint16_t port = 0;
  {
    auto listener = Listener::open("127.0.0.1", 0);
    ASSERT_TRUE(listener);
    port = listener->port();
  }
  auto c = Connection::connect("127.0.0.1", port, kPatience);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.status(), Status::kError);
  EXPECT_NE(c.error().find("cannot connect to 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << c.error();
  EXPECT_NE(c.error().find("refused"), std::string::npos) << c.error();
}

TEST(Connection, ConnectToAnUnknownHostIsAClearError) {
  auto c = Connection::connect("no such host.invalid", 3100, kPatience);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().find("cannot resolve"), std::string::npos) << c.error();
}

TEST(Connection, ConnectTimesOutWhenTheServerDoesNotAnswer) {
  // A listener with a full accept queue drops further SYNs, so the handshake never completes.
  auto listener = Listener::open("127.0.0.1", 0, /*backlog=*/0);
  ASSERT_TRUE(listener);
  std::vector<Connection> queued;
  for (int i = 0; i < 16; ++i) {
    auto c = Connection::connect("127.0.0.1", listener->port(), 200ms);
    if (c) {
      queued.push_back(std::move(*c));
      continue;
    }
    EXPECT_EQ(c.status(), Status::kTimeout) << c.error();
    EXPECT_NE(c.error().find("timed out after 200 ms"), std::string::npos) << c.error();
    return;
  }
  GTEST_SKIP() << "this kernel kept completing handshakes beyond the backlog";
}

}  // namespace
}  // namespace roost::net
