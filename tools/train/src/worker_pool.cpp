#include "roost/train/worker_pool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace roost::train {

namespace {

bool writeAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Child protocol, per job: u64 index, u8 ok, then `fields` doubles, or u32 length + message.
[[noreturn]] void childMain(int fd, std::size_t first, std::size_t step, std::size_t count,
                            std::size_t fields, const std::function<std::vector<double>(std::size_t)>& job) {
  for (std::size_t i = first; i < count; i += step) {
    const std::uint64_t index = i;
    std::uint8_t ok = 1;
    std::vector<double> values;
    std::string error;
    try {
      values = job(i);
      if (values.size() != fields) throw std::runtime_error("job returned the wrong number of values");
    } catch (const std::exception& e) {
      ok = 0;
      error = e.what();
    }
    bool sent = writeAll(fd, &index, sizeof index) && writeAll(fd, &ok, sizeof ok);
    if (ok) {
      sent = sent && writeAll(fd, values.data(), fields * sizeof(double));
    } else {
      const auto len = static_cast<std::uint32_t>(error.size());
      sent = sent && writeAll(fd, &len, sizeof len) && writeAll(fd, error.data(), len);
    }
    if (!sent || !ok) ::_exit(ok ? 2 : 1);
  }
  ::_exit(0);
}

}  // namespace

std::vector<double> runJobs(std::size_t count, std::size_t fields, unsigned workers,
                            const std::function<std::vector<double>(std::size_t)>& job) {
  std::vector<double> out(count * fields, 0.0);
  const std::size_t n = std::min<std::size_t>(std::max(1u, workers), std::max<std::size_t>(count, 1));
  if (n <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = job(i);
      if (v.size() != fields) throw std::runtime_error("job returned the wrong number of values");
      std::copy(v.begin(), v.end(), out.begin() + static_cast<std::ptrdiff_t>(i * fields));
    }
    return out;
  }
  struct Child {
    pid_t pid;
    int fd;
  };
  std::vector<Child> children;
  for (std::size_t w = 0; w < n; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      for (const auto& c : children)
        ::close(c.fd);
      childMain(fds[1], w, n, count, fields, job);
    }
    ::close(fds[1]);
    children.push_back({pid, fds[0]});
  }
  std::string error;
  std::vector<bool> got(count, false);
  for (const auto& c : children) {
    for (;;) {
      std::uint64_t index = 0;
      std::uint8_t ok = 0;
      if (!readAll(c.fd, &index, sizeof index)) break;
      if (!readAll(c.fd, &ok, sizeof ok) || index >= count) {
        error = "worker sent a truncated result";
        break;
      }
      if (ok) {
        if (!readAll(c.fd, &out[index * fields], fields * sizeof(double))) {
          error = "worker sent a truncated result";
          break;
        }
        got[index] = true;
      } else {
        std::uint32_t len = 0;
        std::string msg;
        if (readAll(c.fd, &len, sizeof len)) {
          msg.resize(len);
          if (!readAll(c.fd, msg.data(), len)) msg = "(truncated message)";
        }
        if (error.empty()) error = msg;
        break;
      }
    }
    ::close(c.fd);
  }
  for (const auto& c : children) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (error.empty() && std::find(got.begin(), got.end(), false) != got.end()) error = "a worker process died";
  if (!error.empty()) throw std::runtime_error(error);
  return out;
}

}  // namespace roost::train
