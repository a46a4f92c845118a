#pragma once
// Many framed connections served by one non-blocking poll() loop, for roost-server: no client, whatever it
// does (garbage, oversized lengths, half a frame and silence, not reading, vanishing), can stall the others.
//
//   net::Server server({.maxFrameSize = 64 << 10, .maxQueuedBytes = 1 << 20});
//   auto agents = server.listen("0.0.0.0", 3100);   // also the monitor port: server.listen("0.0.0.0", 3200)
//   if (!agents) { log("cannot listen: {}", agents.error()); return 1; }
//   for (;;) {
//     const net::PollEvents& ev = server.poll(std::chrono::milliseconds(20));
//     for (net::ConnectionId id : ev.accepted) addSession(id, server.listenerOf(id), server.peer(id));
//     for (const net::IncomingFrame& f : ev.frames) handle(f.id, f.payload);
//     for (const net::ClosedConnection& c : ev.closed) { log("{}: {}", c.id, c.reason); dropSession(c.id); }
//     for (const std::string& e : ev.errors) log("{}", e);
//     server.send(id, payload);              // queued, written as the socket takes it
//     server.close(id, "twelfth player");    // reported back in the next poll's `closed`
//   }
//
// Every closure, whether the peer's, a protocol error, a full send queue, or a call to close(), is
// reported exactly once in `closed`, so the server loop has one place to drop a session.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "roost/net/frame.hpp"
#include "roost/net/listener.hpp"
#include "roost/net/result.hpp"
#include "roost/net/socket.hpp"

namespace roost::net {

// Stable for the server's lifetime; ids are never reused. 0 is never a valid id.
using ConnectionId = std::uint64_t;
// Index of a listening socket, in the order of listen() calls: 0, 1, ...
using ListenerId = std::size_t;

struct ServerOptions {
  std::size_t maxFrameSize = kDefaultMaxFrameSize;  // incoming; a longer length closes the connection
  // Outgoing bytes a connection may have waiting beyond what the kernel buffers; a client that lets it
  // grow past this (it does not read) is disconnected. Must exceed the largest frame sent.
  std::size_t maxQueuedBytes = 8u << 20;
  std::size_t maxConnections = 256;  // beyond it new clients are accepted and closed at once
  // At most this many bytes are read from one connection per poll round, so a flood cannot starve others.
  std::size_t maxReadPerPoll = 256u << 10;
  // Close a connection that sent nothing for this long; 0 disables it.
  std::chrono::milliseconds idleTimeout{0};
};

struct IncomingFrame {
  ConnectionId id;
  std::string payload;
};

struct ClosedConnection {
  ConnectionId id;
  std::string
      reason;  // "peer closed", "peer closed after 10 of 300 payload bytes", "frame length ...",
               // "send queue overflow ...", "connection reset by peer", or the reason given to close()
};

struct PollEvents {
  std::vector<ConnectionId> accepted;  // new connections, in accept order
  std::vector<IncomingFrame> frames;   // complete frames; in arrival order per connection
  std::vector<ClosedConnection> closed;
  std::vector<std::string> errors;  // problems not tied to one connection (accept failing, ...)

  bool empty() const { return accepted.empty() && frames.empty() && closed.empty() && errors.empty(); }
  void clear();
};

class Server {
 public:
  explicit Server(ServerOptions options = {});
  ~Server();
  Server(Server&&) noexcept;
  Server& operator=(Server&&) noexcept;

  // Adds a listening socket (host and port as for Listener::open; port 0: ephemeral, see port()).
  Result<ListenerId> listen(const std::string& host, std::uint16_t port);
  std::uint16_t port(ListenerId listener = 0) const;

  // Accepts, reads, writes and decodes on every socket; returns as soon as there is at least one event, or
  // after `timeout` with none (0: just what is ready now; kNoTimeout: until something happens), or early
  // with none when a signal interrupts the wait (so a SIGTERM flag is seen at once). The returned events
  // stay valid until the next call to poll(); send() and close() may be called while iterating them. A
  // connection's frames come before its closure, so handle `frames`, then `closed`.
  const PollEvents& poll(std::chrono::milliseconds timeout);

  // Queues one frame for `id`; writes what the socket takes at once, the rest during poll(). Returns
  // false when `id` is not open, or when this frame would overflow the send queue; in that case the
  // connection is closed and the next poll() reports why.
  bool send(ConnectionId id, std::string_view payload);
  // Closes `id` now, dropping anything still queued; the next poll() reports it with `reason`.
  // Returns false when `id` was not open.
  bool close(ConnectionId id, std::string reason);
  // Closes every connection (each reported in the next poll()), e.g. at shutdown after flush().
  void closeAll(const std::string& reason);
  // Writes queued data until every queue is empty or `timeout` passes; true when everything went out.
  // Connections that fail meanwhile are closed and reported in the next poll().
  bool flush(std::chrono::milliseconds timeout);

  bool isOpen(ConnectionId id) const;
  std::size_t connectionCount() const;
  std::vector<ConnectionId> connectionIds() const;
  // The peer's address, "127.0.0.1:40312"; empty for an unknown id.
  std::string peer(ConnectionId id) const;
  ListenerId listenerOf(ConnectionId id) const;
  // Bytes accepted by send() but not yet taken by the kernel.
  std::size_t queuedBytes(ConnectionId id) const;

  const ServerOptions& options() const { return options_; }

 private:
  struct Conn;
  void acceptFrom(ListenerId listener);
  void readFrom(Conn& conn);
  bool flushConn(Conn& conn);  // false: the connection failed and was closed
  void closeConn(ConnectionId id, std::string reason);
  void pollRound(int timeoutMs);
  void takePendingClosed();

  ServerOptions options_;
  std::vector<Listener> listeners_;
  std::map<ConnectionId, std::unique_ptr<Conn>> conns_;
  ConnectionId nextId_ = 1;
  PollEvents events_;
  std::vector<ClosedConnection> pendingClosed_;
  std::chrono::steady_clock::time_point acceptPausedUntil_{};
  std::string readBuffer_;
  bool interrupted_ = false;
};

}  // namespace roost::net
