#include "roost/net/server.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <limits>

#include "io.hpp"

namespace roost::net {

namespace {
constexpr std::size_t kReadChunk = 64u << 10;
constexpr int kMaxAcceptsPerRound = 64;
// After accept() fails (out of file descriptors, ...) the listeners rest this long instead of spinning.
constexpr std::chrono::milliseconds kAcceptPause{100};
// With an idle timeout, poll() wakes at least this often to enforce it.
constexpr int kIdleCheckMs = 50;
}  // namespace

struct Server::Conn {
  ConnectionId id;
  ListenerId listener;
  Socket socket;
  std::string peer;
  FrameDecoder decoder;
  std::string out;  // queued frames; out[outOffset..] not yet written
  std::size_t outOffset = 0;
  std::chrono::steady_clock::time_point lastRead;

  std::size_t pending() const { return out.size() - outOffset; }
};

void PollEvents::clear() {
  accepted.clear();
  frames.clear();
  closed.clear();
  errors.clear();
}

Server::Server(ServerOptions options) : options_(options) {}
Server::~Server() = default;
Server::Server(Server&&) noexcept = default;
Server& Server::operator=(Server&&) noexcept = default;

Result<ListenerId> Server::listen(const std::string& host, std::uint16_t port) {
  auto listener = Listener::open(host, port);
  if (!listener) return Result<ListenerId>::failure(listener.status(), listener.error());
  listeners_.push_back(std::move(*listener));
  return listeners_.size() - 1;
}

std::uint16_t Server::port(ListenerId listener) const {
  return listener < listeners_.size() ? listeners_[listener].port() : 0;
}

const PollEvents& Server::poll(std::chrono::milliseconds timeout) {
  events_.clear();
  const detail::Deadline deadline(timeout);
  for (;;) {
    takePendingClosed();
    if (!events_.empty()) break;
    int waitMs = deadline.remainingMs();
    if (options_.idleTimeout.count() > 0 && !conns_.empty()) {
      waitMs = waitMs < 0 ? kIdleCheckMs : std::min(waitMs, kIdleCheckMs);
    }
    const auto now = std::chrono::steady_clock::now();
    if (now < acceptPausedUntil_) {
      const int pauseMs =
          static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(acceptPausedUntil_ - now).count());
      waitMs = waitMs < 0 ? pauseMs : std::min(waitMs, pauseMs);
    }
    if (listeners_.empty() && conns_.empty() && waitMs < 0) break;  // nothing to wait for, ever
    interrupted_ = false;
    pollRound(waitMs);
    takePendingClosed();
    if (!events_.empty() || deadline.passed() || interrupted_) break;
  }
  return events_;
}

void Server::takePendingClosed() {
  for (ClosedConnection& c : pendingClosed_)
    events_.closed.push_back(std::move(c));
  pendingClosed_.clear();
}

void Server::pollRound(int timeoutMs) {
  std::vector<pollfd> fds;
  std::vector<ConnectionId> ids;
  fds.reserve(listeners_.size() + conns_.size());
  ids.reserve(conns_.size());
  const auto now = std::chrono::steady_clock::now();
  const bool accepting = now >= acceptPausedUntil_;
  for (const Listener& l : listeners_)
    fds.push_back({l.fd(), static_cast<short>(accepting ? POLLIN : 0), 0});
  for (const auto& [id, c] : conns_) {
    fds.push_back({c->socket.fd(), static_cast<short>(POLLIN | (c->pending() > 0 ? POLLOUT : 0)), 0});
    ids.push_back(id);
  }
  if (fds.empty() && timeoutMs < 0) return;  // nothing could ever wake us
  const int rc = ::poll(fds.data(), fds.size(), timeoutMs);
  if (rc < 0) {
    if (errno == EINTR) {
      interrupted_ = true;
    } else {
      events_.errors.push_back("poll failed: " + detail::errnoText(errno));
    }
  }
  if (rc > 0) {
    for (ListenerId l = 0; l < listeners_.size(); ++l) {
      if (fds[l].revents & POLLIN) acceptFrom(l);
    }
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const short revents = fds[listeners_.size() + k].revents;
      if (revents == 0) continue;
      auto it = conns_.find(ids[k]);
      if (it == conns_.end()) continue;
      Conn& c = *it->second;
      if (revents & POLLNVAL) {
        closeConn(c.id, "invalid socket");
        continue;
      }
      if ((revents & POLLOUT) && !flushConn(c)) continue;
      if (revents & (POLLIN | POLLHUP | POLLERR)) readFrom(c);
    }
  }
  if (options_.idleTimeout.count() > 0) {
    const auto checked = std::chrono::steady_clock::now();
    std::vector<ConnectionId> idle;
    for (const auto& [id, c] : conns_) {
      if (checked - c->lastRead > options_.idleTimeout) idle.push_back(id);
    }
    for (ConnectionId id : idle) {
      closeConn(id, "idle: nothing received for " + std::to_string(options_.idleTimeout.count()) + " ms");
    }
  }
}

void Server::acceptFrom(ListenerId listener) {
  for (int i = 0; i < kMaxAcceptsPerRound; ++i) {
    auto s = listeners_[listener].acceptSocket();
    if (!s) {
      if (s.status() != Status::kTimeout) {
        events_.errors.push_back(s.error());
        acceptPausedUntil_ = std::chrono::steady_clock::now() + kAcceptPause;
      }
      return;
    }
    if (conns_.size() >= options_.maxConnections) {
      events_.errors.push_back("refused " + peerName(s->fd()) + " on " + listeners_[listener].name() +
                               ": already " + std::to_string(conns_.size()) + " connections (the maximum)");
      continue;  // the socket closes here
    }
    auto c = std::make_unique<Conn>(Conn{nextId_++,
                                         listener,
                                         std::move(*s),
                                         {},
                                         FrameDecoder(options_.maxFrameSize),
                                         {},
                                         0,
                                         std::chrono::steady_clock::now()});
    c->peer = peerName(c->socket.fd());
    events_.accepted.push_back(c->id);
    conns_.emplace(c->id, std::move(c));
  }
}

void Server::readFrom(Conn& c) {
  if (readBuffer_.size() < kReadChunk) readBuffer_.resize(kReadChunk);
  std::size_t budget = std::max<std::size_t>(options_.maxReadPerPoll, 1);
  while (budget > 0) {
    const ssize_t n = ::recv(c.socket.fd(), readBuffer_.data(), std::min(readBuffer_.size(), budget), 0);
    if (n > 0) {
      budget -= static_cast<std::size_t>(n);
      c.lastRead = std::chrono::steady_clock::now();
      const bool intact = c.decoder.feed(std::string_view(readBuffer_.data(), static_cast<std::size_t>(n)));
      while (auto frame = c.decoder.pop())
        events_.frames.push_back({c.id, std::move(*frame)});
      if (!intact) return closeConn(c.id, "protocol error: " + c.decoder.error());
      continue;
    }
    if (n == 0) return closeConn(c.id, detail::withPartial("peer closed", c.decoder));
    const int err = errno;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == EWOULDBLOCK) return;
    if (err == ECONNRESET) return closeConn(c.id, detail::withPartial("connection reset by peer", c.decoder));
    return closeConn(c.id, detail::withPartial("receive failed: " + detail::errnoText(err), c.decoder));
  }
}

bool Server::flushConn(Conn& c) {
  while (c.pending() > 0) {
    const ssize_t n = ::send(c.socket.fd(), c.out.data() + c.outOffset, c.pending(), MSG_NOSIGNAL);
    if (n >= 0) {
      c.outOffset += static_cast<std::size_t>(n);
      continue;
    }
    const int err = errno;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == EWOULDBLOCK) return true;
    closeConn(c.id, (err == EPIPE || err == ECONNRESET ? "peer closed while sending: " : "send failed: ") +
                        detail::errnoText(err));
    return false;
  }
  c.out.clear();
  c.outOffset = 0;
  return true;
}

bool Server::send(ConnectionId id, std::string_view payload) {
  auto it = conns_.find(id);
  if (it == conns_.end()) return false;
  Conn& c = *it->second;
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    closeConn(id, "frame of " + std::to_string(payload.size()) + " bytes does not fit the 32-bit length");
    return false;
  }
  const std::size_t frameBytes = kFrameHeaderSize + payload.size();
  if (c.pending() + frameBytes > options_.maxQueuedBytes) {
    closeConn(id, "send queue overflow: " + std::to_string(c.pending()) + " bytes still queued and " +
                      std::to_string(frameBytes) + " more would exceed the limit of " +
                      std::to_string(options_.maxQueuedBytes) + " (the client is not reading)");
    return false;
  }
  if (c.outOffset > 0 && c.outOffset * 2 >= c.out.size()) {
    c.out.erase(0, c.outOffset);
    c.outOffset = 0;
  }
  appendFrame(c.out, payload);
  return flushConn(c);
}

bool Server::close(ConnectionId id, std::string reason) {
  if (!isOpen(id)) return false;
  closeConn(id, std::move(reason));
  return true;
}

void Server::closeAll(const std::string& reason) {
  for (ConnectionId id : connectionIds())
    closeConn(id, reason);
}

void Server::closeConn(ConnectionId id, std::string reason) {
  if (conns_.erase(id) == 0) return;
  pendingClosed_.push_back({id, std::move(reason)});
}

bool Server::flush(std::chrono::milliseconds timeout) {
  const detail::Deadline deadline(timeout);
  for (;;) {
    std::vector<pollfd> fds;
    for (ConnectionId id : connectionIds()) {  // a copy: flushConn may close (erase) connections
      Conn& c = *conns_.at(id);
      if (c.pending() == 0 || !flushConn(c)) continue;
      if (c.pending() > 0) fds.push_back({c.socket.fd(), POLLOUT, 0});
    }
    if (fds.empty()) return true;
    if (deadline.passed()) return false;
    const int rc = ::poll(fds.data(), fds.size(), deadline.remainingMs());
    if (rc < 0 && errno != EINTR) return false;
  }
}

bool Server::isOpen(ConnectionId id) const {
  return conns_.count(id) != 0;
}

std::size_t Server::connectionCount() const {
  return conns_.size();
}

std::vector<ConnectionId> Server::connectionIds() const {
  std::vector<ConnectionId> ids;
  ids.reserve(conns_.size());
  for (const auto& [id, c] : conns_)
    ids.push_back(id);
  return ids;
}

std::string Server::peer(ConnectionId id) const {
  auto it = conns_.find(id);
  return it == conns_.end() ? std::string() : it->second->peer;
}

ListenerId Server::listenerOf(ConnectionId id) const {
  auto it = conns_.find(id);
  return it == conns_.end() ? std::numeric_limits<ListenerId>::max() : it->second->listener;
}

std::size_t Server::queuedBytes(ConnectionId id) const {
  auto it = conns_.find(id);
  return it == conns_.end() ? 0 : it->second->pending();
}

}  // namespace roost::net
