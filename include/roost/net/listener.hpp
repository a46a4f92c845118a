#pragma once
// A listening TCP socket. The server's poll loop uses it through Server; tests and simple tools can use it
// directly to play the server side of one connection.

#include <chrono>
#include <cstdint>
#include <string>

#include "roost/net/connection.hpp"
#include "roost/net/frame.hpp"
#include "roost/net/result.hpp"
#include "roost/net/socket.hpp"

namespace roost::net {

class Listener {
 public:
  // host: "" / "*" / "0.0.0.0" any IPv4 address, "::" any IPv6 address, "127.0.0.1" / "localhost" loopback,
  // or any address or name of this host. port 0 picks an ephemeral port (read it back with port()).
  static Result<Listener> open(const std::string& host, std::uint16_t port, int backlog = 128);

  std::uint16_t port() const { return port_; }
  int fd() const { return socket_.fd(); }
  // "0.0.0.0:3100", for messages.
  const std::string& name() const { return name_; }

  // One pending connection (non-blocking, TCP_NODELAY set), or kTimeout when none is waiting.
  Result<Socket> acceptSocket();
  // Waits up to `timeout` for a client and wraps it as a blocking-API Connection.
  Result<Connection> accept(std::chrono::milliseconds timeout,
                            std::size_t maxFrameSize = kDefaultMaxFrameSize);

 private:
  Listener(Socket socket, std::uint16_t port, std::string name)
      : socket_(std::move(socket)), port_(port), name_(std::move(name)) {}

  Socket socket_;
  std::uint16_t port_ = 0;
  std::string name_;
};

}  // namespace roost::net
