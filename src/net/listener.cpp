#include "roost/net/listener.hpp"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <cerrno>

#include "io.hpp"

namespace roost::net {

Result<Listener> Listener::open(const std::string& host, std::uint16_t port, int backlog) {
  const std::string what =
      "listen on " + (host.empty() ? std::string("*") : host) + ":" + std::to_string(port);
  auto addresses = detail::resolve(host, port, /*passive=*/true);
  if (!addresses)
    return Result<Listener>::failure(Status::kError, "cannot " + what + ": " + addresses.error());
  const detail::Address& a = addresses->front();
  Socket s(::socket(a.family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!s)
    return Result<Listener>::failure(Status::kError,
                                     "cannot " + what + ": socket: " + detail::errnoText(errno));
  const int one = 1;
  (void)::setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(s.fd(), reinterpret_cast<const sockaddr*>(&a.storage), a.length) != 0) {
    return Result<Listener>::failure(Status::kError, "cannot " + what + ": bind " + detail::addressName(a) +
                                                         ": " + detail::errnoText(errno));
  }
  if (::listen(s.fd(), backlog) != 0) {
    return Result<Listener>::failure(Status::kError,
                                     "cannot " + what + ": listen: " + detail::errnoText(errno));
  }
  const std::uint16_t bound = localPort(s.fd());
  detail::Address named = a;
  if (named.family == AF_INET) {
    reinterpret_cast<sockaddr_in*>(&named.storage)->sin_port = htons(bound);
  } else {
    reinterpret_cast<sockaddr_in6*>(&named.storage)->sin6_port = htons(bound);
  }
  return Listener(std::move(s), bound, detail::addressName(named));
}

Result<Socket> Listener::acceptSocket() {
  for (;;) {
    const int fd = ::accept4(socket_.fd(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd >= 0) {
      detail::setNoDelay(fd);
      return Socket(fd);
    }
    const int err = errno;
    if (err == EINTR) continue;
    // A client that gave up between poll() and accept() shows up as one of these: nothing to report.
    if (err == EAGAIN || err == EWOULDBLOCK || err == ECONNABORTED || err == EPROTO) {
      return Result<Socket>::failure(Status::kTimeout, "no pending connection on " + name_);
    }
    return Result<Socket>::failure(Status::kError, "accept on " + name_ + ": " + detail::errnoText(err));
  }
}

Result<Connection> Listener::accept(std::chrono::milliseconds timeout, std::size_t maxFrameSize) {
  const detail::Deadline deadline(timeout);
  for (;;) {
    auto s = acceptSocket();
    if (s) return Connection(std::move(*s), maxFrameSize);
    if (s.status() != Status::kTimeout) return Result<Connection>::failure(s.status(), s.error());
    const Status w = detail::waitFor(socket_.fd(), POLLIN, deadline);
    if (w == Status::kTimeout) {
      return Result<Connection>::failure(Status::kTimeout, "no client connected to " + name_ + " in time");
    }
    if (w == Status::kError) {
      return Result<Connection>::failure(Status::kError,
                                         "poll on " + name_ + ": " + detail::errnoText(errno));
    }
  }
}

}  // namespace roost::net
