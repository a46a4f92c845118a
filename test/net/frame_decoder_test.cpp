#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "roost/net/frame.hpp"

#include "net_test_support.hpp"

namespace roost::net {
namespace {

std::string frame(std::string_view payload) {
  std::string out;
  encodeFrame(out, payload);
  return out;
}

using test::rawHeader;

std::vector<std::string> drain(FrameDecoder& d) {
  std::vector<std::string> out;
  while (auto f = d.pop())
    out.push_back(*f);
  return out;
}

TEST(FrameHeader, IsBigEndian) {
  EXPECT_EQ(rawHeader(0x01020304u), std::string("\x01\x02\x03\x04", 4));
  EXPECT_EQ(rawHeader(0), std::string(4, '\0'));
  EXPECT_EQ(frame("(syn)"), std::string("\0\0\0\x05(syn)", 9));
}

TEST(FrameEncode, ReusesTheBuffer) {
  std::string buffer;
  encodeFrame(buffer, std::string(1000, 'x'));
  const auto capacity = buffer.capacity();
  const auto* data = buffer.data();
  encodeFrame(buffer, "(syn)");
  EXPECT_EQ(buffer, frame("(syn)"));
  EXPECT_EQ(buffer.capacity(), capacity);
  EXPECT_EQ(buffer.data(), data);
  appendFrame(buffer, "(beam 1 2 3)");
  EXPECT_EQ(buffer, frame("(syn)") + frame("(beam 1 2 3)"));
}

TEST(FrameDecoder, RoundTrip) {
  FrameDecoder d;
  const std::string msg = "(time (now 8.54))(GS (unum 1) (team left) (t 0.00) (pm BeforeKickOff))";
  ASSERT_TRUE(d.feed(frame(msg)));
  ASSERT_TRUE(d.hasFrame());
  EXPECT_EQ(d.pop(), msg);
  EXPECT_FALSE(d.hasFrame());
  EXPECT_TRUE(d.atFrameBoundary());
  EXPECT_EQ(d.bytesConsumed(), msg.size() + 4);
}

TEST(FrameDecoder, ByteByByte) {
  FrameDecoder d;
  const std::string stream = frame("(scene rsg/agent/nao/nao.rsg)") + frame("") + frame("(syn)");
  std::vector<std::string> got;
  for (char c : stream) {
    ASSERT_TRUE(d.feed(std::string_view(&c, 1)));
    for (auto& f : drain(d))
      got.push_back(f);
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], "(scene rsg/agent/nao/nao.rsg)");
  EXPECT_EQ(got[1], "");
  EXPECT_EQ(got[2], "(syn)");
  EXPECT_TRUE(d.atFrameBoundary());
}

TEST(FrameDecoder, EveryPossibleSplitPoint) {
  const std::string stream = frame("(he1 0.5)(he2 -0.25)") + frame("(say hello)");
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    FrameDecoder d;
    ASSERT_TRUE(d.feed(std::string_view(stream).substr(0, cut)));
    ASSERT_TRUE(d.feed(std::string_view(stream).substr(cut)));
    const auto got = drain(d);
    ASSERT_EQ(got.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(got[0], "(he1 0.5)(he2 -0.25)");
    EXPECT_EQ(got[1], "(say hello)");
  }
}

TEST(FrameDecoder, ManyFramesInOneRead) {
  FrameDecoder d;
  std::string stream;
  for (int i = 0; i < 1000; ++i)
    appendFrame(stream, "(syn " + std::to_string(i) + ")");
  ASSERT_TRUE(d.feed(stream));
  EXPECT_EQ(d.frameCount(), 1000u);
  const auto got = drain(d);
  ASSERT_EQ(got.size(), 1000u);
  for (int i = 0; i < 1000; ++i)
    EXPECT_EQ(got[static_cast<std::size_t>(i)], "(syn " + std::to_string(i) + ")");
}

TEST(FrameDecoder, ZeroLengthFrameIsAnEmptyMessage) {
  FrameDecoder d;
  ASSERT_TRUE(d.feed(rawHeader(0)));
  ASSERT_TRUE(d.hasFrame());
  EXPECT_EQ(d.pop(), "");
  EXPECT_TRUE(d.atFrameBoundary());
}

TEST(FrameDecoder, FrameOfExactlyTheMaximumIsAccepted) {
  FrameDecoder d(16);
  ASSERT_TRUE(d.feed(frame(std::string(16, 'a'))));
  EXPECT_EQ(d.pop(), std::string(16, 'a'));
}

TEST(FrameDecoder, OversizedLengthBreaksTheStreamWithoutAllocating) {
  FrameDecoder d(1024);
  ASSERT_TRUE(d.feed(frame("(ok)")));
  EXPECT_FALSE(d.feed(rawHeader(1025) + "more bytes"));
  EXPECT_TRUE(d.failed());
  EXPECT_NE(d.error().find("frame length 1025"), std::string::npos) << d.error();
  EXPECT_NE(d.error().find("stream offset 8"), std::string::npos) << d.error();
  EXPECT_NE(d.error().find("maximum of 1024"), std::string::npos) << d.error();
  EXPECT_LT(d.partialCapacity(), 1024u);
  // The frame before the bad length is still there; nothing after it is decoded.
  EXPECT_EQ(d.pop(), "(ok)");
  EXPECT_FALSE(d.feed(frame("(later)")));
  EXPECT_FALSE(d.hasFrame());
}

TEST(FrameDecoder, NegativeAsInt32LengthsAreRejected) {
  for (std::uint32_t length : {0x80000000u, 0x80000001u, 0xfffffffeu, 0xffffffffu}) {
    FrameDecoder d;
    EXPECT_FALSE(d.feed(rawHeader(length)));
    EXPECT_NE(d.error().find("frame length " + std::to_string(length)), std::string::npos) << d.error();
    EXPECT_NE(d.error().find("negative"), std::string::npos) << d.error();
    EXPECT_LT(d.partialCapacity(), 1024u);
  }
}

TEST(FrameDecoder, LargeDeclaredLengthGrowsOnlyWithArrivingBytes) {
  FrameDecoder d(64u << 20);
  ASSERT_TRUE(d.feed(rawHeader(60u << 20) + "just a few bytes"));
  EXPECT_LT(d.partialCapacity(), 1u << 20);
  EXPECT_EQ(d.partialDescription(), "after 16 of 62914560 payload bytes");
}

TEST(FrameDecoder, GarbageTextReadsAsAnOversizedLength) {
  FrameDecoder d;
  // A client that forgets the length prefix: "(sce" is 0x28736365, far over the limit.
  EXPECT_FALSE(d.feed("(scene rsg/agent/nao/nao.rsg)"));
  EXPECT_NE(d.error().find("frame length 678650725"), std::string::npos) << d.error();
}

TEST(FrameDecoder, DescribesWhatAnInterruptedFrameLeftBehind) {
  FrameDecoder d;
  EXPECT_EQ(d.partialDescription(), "");
  ASSERT_TRUE(d.feed(rawHeader(300).substr(0, 2)));
  EXPECT_FALSE(d.atFrameBoundary());
  EXPECT_EQ(d.partialDescription(), "after 2 of 4 header bytes");
  ASSERT_TRUE(d.feed(rawHeader(300).substr(2) + std::string(10, 'x')));
  EXPECT_EQ(d.partialDescription(), "after 10 of 300 payload bytes");
}

TEST(FrameDecoder, RandomFramesInRandomPieces) {
  std::mt19937 rng(20261213);
  for (int round = 0; round < 200; ++round) {
    std::vector<std::string> sent;
    std::string stream;
    const int count = std::uniform_int_distribution<int>(1, 20)(rng);
    for (int i = 0; i < count; ++i) {
      std::string payload(std::uniform_int_distribution<std::size_t>(0, 3000)(rng), '\0');
      for (char& c : payload)
        c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
      appendFrame(stream, payload);
      sent.push_back(std::move(payload));
    }
    FrameDecoder d;
    std::vector<std::string> got;
    for (std::size_t off = 0; off < stream.size();) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 700)(rng);
      ASSERT_TRUE(d.feed(std::string_view(stream).substr(off, n)));
      for (auto& f : drain(d))
        got.push_back(std::move(f));
      off += n;
    }
    EXPECT_EQ(got, sent) << "round " << round;
    EXPECT_TRUE(d.atFrameBoundary());
  }
}

TEST(FrameDecoder, RandomBytesNeverOverrunTheLimit) {
  std::mt19937 rng(7);
  for (int round = 0; round < 500; ++round) {
    std::string junk(std::uniform_int_distribution<std::size_t>(0, 200)(rng), '\0');
    for (char& c : junk)
      c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    FrameDecoder d(64);
    const bool intact = d.feed(junk);
    EXPECT_EQ(intact, !d.failed());
    std::size_t total = 0;
    while (auto f = d.pop()) {
      EXPECT_LE(f->size(), 64u);
      total += f->size() + kFrameHeaderSize;
    }
    EXPECT_LE(total, junk.size());
    EXPECT_LE(d.partialCapacity(), 64u << 10);
  }
}

TEST(FrameDecoder, ResetClearsEverything) {
  FrameDecoder d(8);
  ASSERT_FALSE(d.feed(rawHeader(9)));
  d.reset();
  EXPECT_FALSE(d.failed());
  ASSERT_TRUE(d.feed(frame("(a)")));
  EXPECT_EQ(d.pop(), "(a)");
}

}  // namespace
}  // namespace roost::net
