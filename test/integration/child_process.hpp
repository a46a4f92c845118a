#pragma once
// Starts a real program for an integration test, reads its standard output line by line, and makes sure
// it is gone when the test ends (the whole process group is killed in the destructor).

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace roost::test {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line of standard output, or nullopt on timeout or end of output.
  std::optional<std::string> readLine(std::chrono::milliseconds timeout);
  // Reads lines until one contains `needle`; returns it, or nullopt on timeout / end of output.
  std::optional<std::string> waitForLine(const std::string& needle, std::chrono::milliseconds timeout);
  // Waits for the process to end; its exit status, or nullopt on timeout (the process is left running).
  std::optional<int> wait(std::chrono::milliseconds timeout);
  void terminate();  // SIGTERM to the process group
  int pid() const { return pid_; }
  // Everything read from standard output so far.
  const std::string& output() const { return output_; }

 private:
  int pid_ = -1;
  int stdoutFd_ = -1;
  std::string buffer_;
  std::string output_;
  std::optional<int> exitStatus_;
};

}  // namespace roost::test
