#include "roost/view/chromium.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace roost::view {
namespace {

std::string onPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// Runs argv with standard output and error into `output`; returns the exit status (-1 when it did not run).
int run(const std::vector<std::string>& argv, const std::filesystem::path& output) {
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string findChromium(const std::string& preferred) {
  if (!preferred.empty()) return ::access(preferred.c_str(), X_OK) == 0 ? preferred : "";
  if (const char* env = std::getenv("ROOST_CHROMIUM"); env && *env)
    return ::access(env, X_OK) == 0 ? env : "";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (auto found = onPath(name); !found.empty()) return found;
  return "";
}

void takeScreenshot(const std::string& chromium, const Screenshot& shot) {
  namespace fs = std::filesystem;
  char pattern[] = "/tmp/roost-view-XXXXXX";
  if (!::mkdtemp(pattern)) throw std::runtime_error("cannot make a temporary folder for chromium");
  const fs::path profile = pattern;
  const fs::path log = profile / "chromium.log";
  const fs::path output = fs::absolute(shot.output);
  std::error_code ec;
  fs::remove(output, ec);
  const std::vector<std::string> argv = {
      chromium,
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--disable-quic",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--hide-scrollbars",
      "--user-data-dir=" + (profile / "profile").string(),
      "--window-size=" + std::to_string(shot.width) + "," + std::to_string(shot.height),
      "--virtual-time-budget=2000",
      "--screenshot=" + output.string(),
      "file://" + fs::absolute(shot.page).string() + "#" + shot.fragment};
  const int status = run(argv, log);
  std::string text;
  if (std::ifstream in(log); in) text.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove_all(profile, ec);
  if (status != 0 || !fs::exists(output) || fs::file_size(output, ec) == 0)
    throw std::runtime_error(chromium + " did not write " + output.string() + " (exit status " +
                             std::to_string(status) + "):\n" + text);
}

}  // namespace roost::view
