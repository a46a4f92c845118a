#include "match_fixture.hpp"

#include <unistd.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>

namespace roost::test {

std::string firstLogDifference(const std::string& a, const std::string& b) {
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] != b[i]) return "line " + std::to_string(line) + ": " + a.substr(start, 300);
    if (a[i] == '\n') {
      ++line;
      start = i + 1;
    }
  }
  return a.size() == b.size() ? "" : "one log is longer, after line " + std::to_string(line);
}

void MatchFixture::SetUp() {
  std::random_device rd;
  dir_ = std::filesystem::temp_directory_path() /
         ("roost_it_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
  std::filesystem::create_directories(dir_);
  logPath_ = dir_ / "game.jsonl";
}

void MatchFixture::TearDown() {
  agents_.clear();
  server_.reset();
  std::error_code ec;
  if (!HasFailure())
    std::filesystem::remove_all(dir_, ec);
  else
    std::cerr << "kept the files of the failed test in " << dir_ << "\n";
}

void MatchFixture::startServer(std::vector<std::string> extraArgs) {
  std::vector<std::string> argv{ROOST_SERVER_BIN, "--port",         "0", "--monitor-port", "0",
                                "--log",          logPath_.string()};
  argv.insert(argv.end(), extraArgs.begin(), extraArgs.end());
  server_ = std::make_unique<ChildProcess>(argv);
  const auto line = server_->waitForLine("listening on port", std::chrono::seconds(20));
  ASSERT_TRUE(line) << "roost-server did not report its port";
  port_ = std::stoi(line->substr(line->rfind(' ') + 1));
  ASSERT_GT(port_, 0);
  const auto monitorLine = server_->waitForLine("monitor on port", std::chrono::seconds(20));
  ASSERT_TRUE(monitorLine) << "roost-server did not report its monitor port";
  monitorPort_ = std::stoi(monitorLine->substr(monitorLine->rfind(' ') + 1));
  ASSERT_GT(monitorPort_, 0);
}

ChildProcess& MatchFixture::startAgent(const std::string& team, int unum,
                                       std::vector<std::string> extraArgs) {
  std::vector<std::string> argv{
      ROOST_AGENT_BIN,       "--host", "127.0.0.1", "--port",
      std::to_string(port_), "--team", team,        "--unum",
      std::to_string(unum),  "--sync", "--conf",    std::string(ROOST_SOURCE_DIR) + "/conf/agent.xml"};
  argv.insert(argv.end(), extraArgs.begin(), extraArgs.end());
  agents_.push_back(std::make_unique<ChildProcess>(argv));
  return *agents_.back();
}

void MatchFixture::waitForJoin(const std::string& team, int unum) {
  const std::string needle = "roost-server: " + team + " #" + std::to_string(unum) + " joined";
  ASSERT_TRUE(server_->waitForLine(needle, std::chrono::seconds(30)))
      << "no '" << needle << "' from the server";
}

int MatchFixture::waitForServer(std::chrono::seconds timeout) {
  const auto status = server_->wait(timeout);
  return status ? *status : -1;
}

std::vector<nlohmann::json> MatchFixture::readLog() const {
  std::ifstream in(logPath_);
  std::vector<nlohmann::json> cycles;
  for (std::string line; std::getline(in, line);)
    cycles.push_back(nlohmann::json::parse(line));
  return cycles;
}

std::string MatchFixture::readLogText() const {
  std::ifstream in(logPath_);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace roost::test
