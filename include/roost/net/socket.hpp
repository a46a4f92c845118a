#pragma once
// An owned file descriptor (move-only, closed on destruction) and the small socket helpers the client and
// the server share.

#include <chrono>
#include <cstdint>
#include <string>

#include "roost/net/result.hpp"

namespace roost::net {

// Waiting without a bound, where an operation takes a timeout.
inline constexpr std::chrono::milliseconds kNoTimeout{-1};

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& other) noexcept : fd_(other.release()) {}
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() { close(); }

  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  explicit operator bool() const { return valid(); }
  int release();
  void close();

 private:
  int fd_ = -1;
};

// "127.0.0.1:3100" / "[::1]:3100" for the peer of a connected socket, "?" when unknown.
std::string peerName(int fd);
// The local port a socket is bound to, 0 when unknown.
std::uint16_t localPort(int fd);

}  // namespace roost::net
