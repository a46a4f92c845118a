#pragma once
// One framed TCP connection with a blocking API, for the agent (one socket, block until the server speaks):
//
//   auto conn = net::Connection::connect("localhost", 3100, std::chrono::seconds(5));
//   if (!conn) { log("cannot connect: {}", conn.error()); return 1; }
//   conn->sendFrame("(scene rsg/agent/nao/nao.rsg)");
//   for (;;) {
//     net::Received msg = conn->receiveFrame(std::chrono::seconds(10));
//     if (msg.status != net::Status::kOk) { log("server: {}", msg.reason); break; }
//     handle(msg.payload);
//   }
//
// The socket is non-blocking underneath; every wait is a poll() with the caller's timeout. SIGPIPE is never
// raised (MSG_NOSIGNAL), TCP_NODELAY is set. After a protocol error, an EOF, a reset or a send that stopped
// mid-frame, the socket is closed and every later call fails with that same status and reason (frames that
// arrived complete before it are still returned first).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "roost/net/frame.hpp"
#include "roost/net/result.hpp"
#include "roost/net/socket.hpp"

namespace roost::net {

struct Received {
  Status status = Status::kOk;
  std::string payload;  // the frame, when status is kOk
  std::string reason;   // why not, otherwise ("peer closed after 10 of 300 payload bytes", ...)

  bool ok() const { return status == Status::kOk; }
  explicit operator bool() const { return ok(); }
};

class Connection {
 public:
  // Resolves host (IPv4 addresses first, then IPv6) and tries each address until one connects; `timeout`
  // bounds the whole attempt. Fails with kTimeout or kError and a reason naming host, port and cause.
  static Result<Connection> connect(const std::string& host, std::uint16_t port,
                                    std::chrono::milliseconds timeout,
                                    std::size_t maxFrameSize = kDefaultMaxFrameSize);
  // Not connected: every call fails with kClosed (a placeholder until connect() succeeds).
  Connection() = default;
  // Adopts a connected socket (e.g. from Listener::acceptSocket).
  explicit Connection(Socket socket, std::size_t maxFrameSize = kDefaultMaxFrameSize);

  Connection(Connection&&) noexcept = default;
  Connection& operator=(Connection&&) noexcept = default;

  // Writes header + payload completely (partial writes, EINTR and EAGAIN handled). A timeout before the
  // first byte leaves the connection usable; a timeout or error mid-frame closes it (the stream would be
  // out of step).
  Outcome sendFrame(std::string_view payload, std::chrono::milliseconds timeout = kNoTimeout);
  // Writes raw bytes with no framing (tests, and tools that speak for a broken client).
  Outcome sendBytes(std::string_view bytes, std::chrono::milliseconds timeout = kNoTimeout);

  // The next frame, waiting up to `timeout` (0: only what has already arrived; kNoTimeout: forever).
  Received receiveFrame(std::chrono::milliseconds timeout);
  // A complete frame is already buffered: receiveFrame(0) will return it.
  bool hasBufferedFrame() const { return decoder_.hasFrame(); }

  bool isOpen() const { return socket_.valid(); }
  void close();
  int fd() const { return socket_.fd(); }
  const std::string& peer() const { return peer_; }

 private:
  Outcome sendParts(std::string_view a, std::string_view b, std::chrono::milliseconds timeout);
  void fail(Status status, std::string reason);  // closes the socket, remembering why

  Socket socket_;
  std::string peer_;
  FrameDecoder decoder_;
  std::string readBuffer_;
  Status closedStatus_ = Status::kClosed;
  std::string closedReason_ = "connection is closed";
};

}  // namespace roost::net
