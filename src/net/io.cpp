#include "io.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace roost::net::detail {

Result<std::vector<Address>> resolve(const std::string& host, std::uint16_t port, bool passive) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_protocol = IPPROTO_TCP;
  const char* node = host.c_str();
  if (passive) {
    hints.ai_flags = AI_PASSIVE;
    if (host.empty() || host == "*") {
      node = nullptr;
      hints.ai_family = AF_INET;
    }
  }
  const std::string service = std::to_string(port);
  addrinfo* list = nullptr;
  const int rc = ::getaddrinfo(node, service.c_str(), &hints, &list);
  if (rc != 0) {
    const std::string why = rc == EAI_SYSTEM ? errnoText(errno) : ::gai_strerror(rc);
    return Result<std::vector<Address>>::failure(Status::kError, "cannot resolve '" + host + "': " + why);
  }
  std::vector<Address> out;
  for (const addrinfo* ai = list; ai != nullptr; ai = ai->ai_next) {
    if (ai->ai_addrlen > sizeof(sockaddr_storage)) continue;
    if (ai->ai_family != AF_INET && ai->ai_family != AF_INET6) continue;
    Address a;
    std::memcpy(&a.storage, ai->ai_addr, ai->ai_addrlen);
    a.length = ai->ai_addrlen;
    a.family = ai->ai_family;
    out.push_back(a);
  }
  ::freeaddrinfo(list);
  std::stable_partition(out.begin(), out.end(), [](const Address& a) { return a.family == AF_INET; });
  if (out.empty()) {
    return Result<std::vector<Address>>::failure(Status::kError,
                                                 "'" + host + "' has no IPv4 or IPv6 address");
  }
  return out;
}

std::string addressName(const sockaddr* addr, socklen_t length) {
  char text[INET6_ADDRSTRLEN] = "?";
  if (addr->sa_family == AF_INET && length >= static_cast<socklen_t>(sizeof(sockaddr_in))) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(addr);
    ::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text);
    return std::string(text) + ":" + std::to_string(ntohs(in->sin_port));
  }
  if (addr->sa_family == AF_INET6 && length >= static_cast<socklen_t>(sizeof(sockaddr_in6))) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(addr);
    ::inet_ntop(AF_INET6, &in6->sin6_addr, text, sizeof text);
    std::string name = "[";
    name += text;
    name += "]:";
    name += std::to_string(ntohs(in6->sin6_port));
    return name;
  }
  return "?";
}

std::string errnoText(int err) {
  char buffer[256];
  // GNU strerror_r returns the message pointer (which may or may not be buffer).
  return ::strerror_r(err, buffer, sizeof buffer);
}

std::string withPartial(std::string reason, const FrameDecoder& decoder) {
  if (!decoder.atFrameBoundary()) {
    reason += ' ';
    reason += decoder.partialDescription();
  }
  return reason;
}

bool setNonBlocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

void setNoDelay(int fd) {
  const int one = 1;
  // Failure only costs latency, and happens only on non-TCP sockets: ignored.
  (void)::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

Deadline::Deadline(std::chrono::milliseconds timeout)
    : forever_(timeout.count() < 0),
      end_(std::chrono::steady_clock::now() + std::max(timeout, std::chrono::milliseconds{0})) {}

int Deadline::remainingMs() const {
  if (forever_) return -1;
  const auto left = end_ - std::chrono::steady_clock::now();
  if (left <= std::chrono::steady_clock::duration::zero()) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return static_cast<int>(std::min<decltype(ms)>(ms, 1 << 30));
}

bool Deadline::passed() const {
  return !forever_ && std::chrono::steady_clock::now() >= end_;
}

Status waitFor(int fd, short events, const Deadline& deadline, short* revents) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = ::poll(&p, 1, deadline.remainingMs());
    if (rc > 0) {
      if (revents != nullptr) *revents = p.revents;
      return Status::kOk;
    }
    if (rc == 0) {
      if (deadline.passed()) return Status::kTimeout;
      continue;
    }
    if (errno != EINTR) return Status::kError;
  }
}

}  // namespace roost::net::detail
