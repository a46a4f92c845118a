#pragma once
// Internal helpers shared by the client and the server: addresses, socket options, deadlines.

#include <netdb.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "roost/net/frame.hpp"
#include "roost/net/result.hpp"

namespace roost::net::detail {

struct Address {
  sockaddr_storage storage{};
  socklen_t length = 0;
  int family = 0;
};

// All addresses for host:port, IPv4 before IPv6. `passive`: for bind(); "" and "*" mean any IPv4 address.
Result<std::vector<Address>> resolve(const std::string& host, std::uint16_t port, bool passive);
std::string addressName(const sockaddr* addr, socklen_t length);
inline std::string addressName(const Address& a) {
  return addressName(reinterpret_cast<const sockaddr*>(&a.storage), a.length);
}

std::string errnoText(int err);
// reason + " after N of M payload bytes" when the decoder is in the middle of a frame.
std::string withPartial(std::string reason, const FrameDecoder& decoder);
bool setNonBlocking(int fd);
void setNoDelay(int fd);

// A point in time to wait until; a negative timeout means no deadline.
class Deadline {
 public:
  explicit Deadline(std::chrono::milliseconds timeout);
  // Milliseconds left for poll(): -1 without deadline, 0 once passed (rounded up, so never 0 too early).
  int remainingMs() const;
  bool passed() const;

 private:
  bool forever_;
  std::chrono::steady_clock::time_point end_;
};

// Waits for `events` on fd: kOk when ready (revents in *revents), kTimeout, or kError.
Status waitFor(int fd, short events, const Deadline& deadline, short* revents = nullptr);

}  // namespace roost::net::detail
