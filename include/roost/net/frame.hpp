#pragma once
// The rcssserver3d framing, both directions: a 4-byte big-endian unsigned payload length, then the payload
// (the S-expression text, no terminating NUL).
//
// Zero-length frames (rcssserver3d never sends one) are accepted and delivered as empty payloads; the layer
// above decides what an empty message means (the protocol codec treats it as a message with nothing in it).

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

namespace roost::net {

inline constexpr std::size_t kFrameHeaderSize = 4;

// Large enough for any agent or monitor message rcssserver3d sends (the biggest, a monitor's full scene
// graph, is a few hundred KB); small enough that a hostile length costs nothing.
inline constexpr std::size_t kDefaultMaxFrameSize = 4u << 20;

// The 4 header bytes for a payload of `size` bytes (size must fit in 32 bits).
std::array<char, kFrameHeaderSize> frameHeader(std::uint32_t size);

// Appends header + payload to `out` (a reusable buffer: clear() it first to encode just one frame).
void appendFrame(std::string& out, std::string_view payload);

// Clears `out` and writes one frame into it; keeps out's capacity, so reusing the buffer does not allocate.
void encodeFrame(std::string& out, std::string_view payload);

// Turns a byte stream, delivered in pieces of any size (one byte at a time is fine), into frames.
// A length over maxFrameSize (which includes every length that would be negative as an int32) breaks the
// stream: the decoder stops, error() names the length and the stream offset, and the connection must be
// closed. The payload buffer grows only as payload bytes arrive, so a hostile length never allocates.
class FrameDecoder {
 public:
  explicit FrameDecoder(std::size_t maxFrameSize = kDefaultMaxFrameSize);

  // Consumes all of `bytes`. Returns false when the stream is (or already was) broken.
  bool feed(std::string_view bytes);

  bool hasFrame() const { return !ready_.empty(); }
  std::size_t frameCount() const { return ready_.size(); }
  // The oldest complete frame's payload, or nothing.
  std::optional<std::string> pop();

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  // No partial header or payload is buffered: the stream may end here cleanly.
  bool atFrameBoundary() const { return headerFill_ == 0 && !inPayload_; }
  // What a peer that stops now leaves behind, e.g. "after 2 of 4 header bytes" or
  // "after 100 of 350 payload bytes"; empty at a frame boundary.
  std::string partialDescription() const;

  std::size_t maxFrameSize() const { return maxFrameSize_; }
  std::uint64_t bytesConsumed() const { return consumed_; }
  // Bytes of the frame in progress held in memory (for tests and memory accounting).
  std::size_t partialCapacity() const { return current_.capacity(); }

  // Back to the initial state (also clears an error and queued frames).
  void reset();

 private:
  std::size_t maxFrameSize_;
  std::array<unsigned char, kFrameHeaderSize> header_{};
  std::size_t headerFill_ = 0;
  bool inPayload_ = false;
  std::uint32_t expected_ = 0;
  std::string current_;
  std::deque<std::string> ready_;
  std::string error_;
  std::uint64_t consumed_ = 0;
};

}  // namespace roost::net
