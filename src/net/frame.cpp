#include "roost/net/frame.hpp"

#include <algorithm>

namespace roost::net {

namespace {
// Payload buffers start at most this big and then grow with the bytes that actually arrive.
constexpr std::size_t kInitialReserve = 64u << 10;
}  // namespace

std::array<char, kFrameHeaderSize> frameHeader(std::uint32_t size) {
  return {static_cast<char>((size >> 24) & 0xff), static_cast<char>((size >> 16) & 0xff),
          static_cast<char>((size >> 8) & 0xff), static_cast<char>(size & 0xff)};
}

void appendFrame(std::string& out, std::string_view payload) {
  const auto header = frameHeader(static_cast<std::uint32_t>(payload.size()));
  out.append(header.data(), header.size());
  out.append(payload);
}

void encodeFrame(std::string& out, std::string_view payload) {
  out.clear();
  appendFrame(out, payload);
}

FrameDecoder::FrameDecoder(std::size_t maxFrameSize) : maxFrameSize_(maxFrameSize) {}

bool FrameDecoder::feed(std::string_view bytes) {
  if (failed()) return false;
  while (!bytes.empty()) {
    if (!inPayload_) {
      while (headerFill_ < kFrameHeaderSize && !bytes.empty()) {
        header_[headerFill_++] = static_cast<unsigned char>(bytes.front());
        bytes.remove_prefix(1);
        ++consumed_;
      }
      if (headerFill_ < kFrameHeaderSize) break;
      headerFill_ = 0;
      expected_ = (std::uint32_t{header_[0]} << 24) | (std::uint32_t{header_[1]} << 16) |
                  (std::uint32_t{header_[2]} << 8) | std::uint32_t{header_[3]};
      if (expected_ > maxFrameSize_) {
        error_ = "frame length " + std::to_string(expected_);
        if (expected_ >= 0x80000000u) error_ += " (negative as a signed 32-bit length)";
        error_ += " at stream offset " + std::to_string(consumed_ - kFrameHeaderSize) +
                  " exceeds the maximum of " + std::to_string(maxFrameSize_) + " bytes";
        return false;
      }
      if (expected_ == 0) {
        ready_.emplace_back();
        continue;
      }
      inPayload_ = true;
      current_.clear();
      current_.reserve(std::min<std::size_t>(expected_, kInitialReserve));
    }
    const std::size_t take = std::min<std::size_t>(expected_ - current_.size(), bytes.size());
    current_.append(bytes.data(), take);
    bytes.remove_prefix(take);
    consumed_ += take;
    if (current_.size() == expected_) {
      ready_.push_back(std::move(current_));
      current_ = std::string();
      inPayload_ = false;
    }
  }
  return true;
}

std::optional<std::string> FrameDecoder::pop() {
  if (ready_.empty()) return std::nullopt;
  std::string frame = std::move(ready_.front());
  ready_.pop_front();
  return frame;
}

std::string FrameDecoder::partialDescription() const {
  if (inPayload_) {
    return "after " + std::to_string(current_.size()) + " of " + std::to_string(expected_) + " payload bytes";
  }
  if (headerFill_ > 0) {
    return "after " + std::to_string(headerFill_) + " of " + std::to_string(kFrameHeaderSize) +
           " header bytes";
  }
  return {};
}

void FrameDecoder::reset() {
  headerFill_ = 0;
  inPayload_ = false;
  expected_ = 0;
  current_ = std::string();
  ready_.clear();
  error_.clear();
  consumed_ = 0;
}

}  // namespace roost::net
