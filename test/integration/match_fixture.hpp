#pragma once
// Starts the real roost-server (sync mode, ephemeral port, game log in a temporary folder) and real
// roost-agent processes for an integration test; everything started is killed when the fixture ends.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace roost::test {

// The first line where two game logs differ, for a readable failure ("" when they are the same).
std::string firstLogDifference(const std::string& a, const std::string& b);

class MatchFixture : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Starts the server (real-time unless extraArgs has --sync, monitor port ephemeral) and reads its ports.
  void startServer(std::vector<std::string> extraArgs);
  ChildProcess& startAgent(const std::string& team, int unum, std::vector<std::string> extraArgs = {});
  // Waits for the server to exit by itself (e.g. --stop-after) and returns its exit status.
  // Waits until the server says the player has joined its team (so the next team to join plays right).
  void waitForJoin(const std::string& team, int unum);
  int waitForServer(std::chrono::seconds timeout = std::chrono::seconds(120));
  std::vector<nlohmann::json> readLog() const;
  std::string readLogText() const;

  std::filesystem::path dir_;
  std::filesystem::path logPath_;
  std::unique_ptr<ChildProcess> server_;
  std::vector<std::unique_ptr<ChildProcess>> agents_;
  int port_ = 0;
  int monitorPort_ = 0;
};

}  // namespace roost::test
