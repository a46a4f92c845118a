#include "roost/net/connection.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>

#include <cerrno>
#include <limits>

#include "io.hpp"

namespace roost::net {

namespace {
constexpr std::size_t kReadChunk = 64u << 10;

}  // namespace

Result<Connection> Connection::connect(const std::string& host, std::uint16_t port,
                                       std::chrono::milliseconds timeout, std::size_t maxFrameSize) {
  const std::string target = host + ":" + std::to_string(port);
  auto addresses = detail::resolve(host, port, /*passive=*/false);
  if (!addresses) {
    return Result<Connection>::failure(Status::kError,
                                       "cannot connect to " + target + ": " + addresses.error());
  }
  const detail::Deadline deadline(timeout);
  std::string failures;
  bool timedOut = false;
  for (const detail::Address& a : *addresses) {
    if (!failures.empty()) failures += "; ";
    const std::string name = detail::addressName(a);
    Socket s(::socket(a.family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
    if (!s) {
      failures += name + ": socket: " + detail::errnoText(errno);
      continue;
    }
    int err = ::connect(s.fd(), reinterpret_cast<const sockaddr*>(&a.storage), a.length) == 0 ? 0 : errno;
    if (err == EINTR) err = EINPROGRESS;  // the connection attempt goes on asynchronously
    if (err == EINPROGRESS) {
      const Status w = detail::waitFor(s.fd(), POLLOUT, deadline);
      if (w == Status::kTimeout) {
        failures += name + ": timed out after " + std::to_string(timeout.count()) + " ms";
        timedOut = true;
        break;  // the timeout bounds the whole attempt, not each address
      }
      if (w == Status::kError) {
        err = errno;
      } else {
        socklen_t length = sizeof err;
        if (::getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &err, &length) != 0) err = errno;
      }
    }
    if (err == 0) {
      detail::setNoDelay(s.fd());
      return Connection(std::move(s), maxFrameSize);
    }
    failures += name + ": " + detail::errnoText(err);
  }
  return Result<Connection>::failure(timedOut ? Status::kTimeout : Status::kError,
                                     "cannot connect to " + target + ": " + failures);
}

Connection::Connection(Socket socket, std::size_t maxFrameSize)
    : socket_(std::move(socket)), peer_(peerName(socket_.fd())), decoder_(maxFrameSize) {
  if (socket_) {
    detail::setNonBlocking(socket_.fd());
    detail::setNoDelay(socket_.fd());
  }
}

void Connection::close() {
  fail(Status::kClosed, "connection closed locally");
}

void Connection::fail(Status status, std::string reason) {
  if (!socket_) return;
  socket_.close();
  closedStatus_ = status;
  closedReason_ = std::move(reason);
}

Outcome Connection::sendFrame(std::string_view payload, std::chrono::milliseconds timeout) {
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    return {Status::kError,
            "frame of " + std::to_string(payload.size()) + " bytes does not fit the 32-bit length"};
  }
  const auto header = frameHeader(static_cast<std::uint32_t>(payload.size()));
  return sendParts(std::string_view(header.data(), header.size()), payload, timeout);
}

Outcome Connection::sendBytes(std::string_view bytes, std::chrono::milliseconds timeout) {
  return sendParts(bytes, {}, timeout);
}

Outcome Connection::sendParts(std::string_view a, std::string_view b, std::chrono::milliseconds timeout) {
  if (!socket_) return {closedStatus_, closedReason_};
  const detail::Deadline deadline(timeout);
  const std::size_t total = a.size() + b.size();
  std::size_t sent = 0;
  while (sent < total) {
    iovec iov[2];
    int count = 0;
    if (sent < a.size()) {
      iov[count++] = {const_cast<char*>(a.data()) + sent, a.size() - sent};
      if (!b.empty()) iov[count++] = {const_cast<char*>(b.data()), b.size()};
    } else {
      iov[count++] = {const_cast<char*>(b.data()) + (sent - a.size()), total - sent};
    }
    msghdr message{};
    message.msg_iov = iov;
    message.msg_iovlen = static_cast<decltype(message.msg_iovlen)>(count);
    const ssize_t written = ::sendmsg(socket_.fd(), &message, MSG_NOSIGNAL);
    if (written >= 0) {
      sent += static_cast<std::size_t>(written);
      continue;
    }
    int err = errno;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == EWOULDBLOCK) {
      const Status w = detail::waitFor(socket_.fd(), POLLOUT, deadline);
      if (w == Status::kOk) continue;
      if (w == Status::kTimeout) {
        if (sent == 0) return {Status::kTimeout, "send timed out: the peer is not reading"};
        const std::string reason = "send timed out after " + std::to_string(sent) + " of " +
                                   std::to_string(total) + " bytes: the peer is not reading";
        fail(Status::kClosed, reason);
        return {Status::kTimeout, reason};
      }
      err = errno;
    }
    const bool peerGone = err == EPIPE || err == ECONNRESET;
    std::string reason = peerGone ? "peer closed" : "send failed: " + detail::errnoText(err);
    if (sent > 0) reason += " after " + std::to_string(sent) + " of " + std::to_string(total) + " bytes";
    fail(peerGone ? Status::kClosed : Status::kError, reason);
    return {closedStatus_, closedReason_};
  }
  return {};
}

Received Connection::receiveFrame(std::chrono::milliseconds timeout) {
  if (auto frame = decoder_.pop()) return {Status::kOk, std::move(*frame), {}};
  if (!socket_) return {closedStatus_, {}, closedReason_};
  const detail::Deadline deadline(timeout);
  if (readBuffer_.size() < kReadChunk) readBuffer_.resize(kReadChunk);
  for (;;) {
    const ssize_t n = ::recv(socket_.fd(), readBuffer_.data(), readBuffer_.size(), 0);
    if (n > 0) {
      const bool intact = decoder_.feed(std::string_view(readBuffer_.data(), static_cast<std::size_t>(n)));
      if (!intact) fail(Status::kError, "protocol error from " + peer_ + ": " + decoder_.error());
      // Frames that arrived before a broken length are still delivered; the error comes after them.
      if (auto frame = decoder_.pop()) return {Status::kOk, std::move(*frame), {}};
      if (!intact) return {closedStatus_, {}, closedReason_};
      continue;
    }
    if (n == 0) {
      fail(Status::kClosed, detail::withPartial("peer closed", decoder_));
      return {closedStatus_, {}, closedReason_};
    }
    const int err = errno;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == EWOULDBLOCK) {
      const Status w = detail::waitFor(socket_.fd(), POLLIN, deadline);
      if (w == Status::kOk) continue;
      if (w == Status::kTimeout) {
        return {Status::kTimeout, {}, "no frame within " + std::to_string(timeout.count()) + " ms"};
      }
      fail(Status::kError, "poll failed: " + detail::errnoText(errno));
      return {closedStatus_, {}, closedReason_};
    }
    if (err == ECONNRESET) {
      fail(Status::kClosed, detail::withPartial("connection reset by peer", decoder_));
    } else {
      fail(Status::kError, detail::withPartial("receive failed: " + detail::errnoText(err), decoder_));
    }
    return {closedStatus_, {}, closedReason_};
  }
}

}  // namespace roost::net
