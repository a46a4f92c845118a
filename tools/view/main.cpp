// roost-view GAME.jsonl [--agents DIR] [-o match.html]: one self-contained HTML page that plays a
// roost-server game log back (docs/view.md); --png TIME and --heatmap TEAM render that page to a PNG with
// headless Chromium.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>
#include <CLI/CLI.hpp>

#include "roost/view/belief_log.hpp"
#include "roost/view/chromium.hpp"
#include "roost/view/encoding.hpp"
#include "roost/view/game_log.hpp"
#include "roost/view/page.hpp"

namespace {

namespace fs = std::filesystem;
using namespace roost::view;

struct Options {
  std::string game;
  std::string agents;
  std::string output;
  std::optional<double> pngTime;
  std::string heatmap;
  std::string select;
  int stride = 2;
  std::string size = "1200x840";
  std::string chromium;
};

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

// Characters a file URL cannot carry as they are.
std::string fragmentSafe(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

int run(const Options& o) {
  bool broken = false;
  std::ifstream in(o.game, std::ios::binary);
  if (!in) {
    std::cerr << "roost-view: " << o.game << ": cannot open\n";
    return 1;
  }
  MatchEncoder encoder(fs::path(o.game).filename().string(), o.stride);
  const ReadResult read = readGameLog(in, o.game, [&](const Cycle& c) { encoder.add(c); });
  if (read.error) {
    broken = true;
    std::cerr << "roost-view: " << read.error->what() << "\n";
    encoder.addProblem(read.error->what() +
                       (read.cycles ? " (showing the " + std::to_string(read.cycles) + " cycles before it)"
                                    : std::string()));
  }
  if (!o.agents.empty()) {
    for (const BeliefTrack& track : readBeliefDir(o.agents)) {
      if (track.error) {
        broken = true;
        std::cerr << "roost-view: " << track.error->what() << "\n";
        encoder.addProblem(track.error->what());
      }
      if (!track.side.empty() && track.unum > 0) encoder.addBeliefs(track);
    }
  }
  const nlohmann::json data = encoder.finish();
  if (!o.heatmap.empty() && o.heatmap != "left" && o.heatmap != "right") {
    bool known = false;
    for (const auto& [side, name] : data["teams"].items())
      known = known || name == o.heatmap;
    if (!known) {
      std::cerr << "roost-view: --heatmap: no team '" << o.heatmap << "' in " << o.game
                << " (teams: " << data["teams"].dump() << "; or say left or right)\n";
      return 2;
    }
  }
  const std::string page = renderPage(data);

  const bool picture = o.pngTime || !o.heatmap.empty();
  if (!picture) {
    const fs::path out = o.output.empty() ? fs::path(o.game).replace_extension(".html") : fs::path(o.output);
    writeFile(out, page);
    std::printf("roost-view: %s (%zu cycles, %zu frames, %.1f MB)\n", out.c_str(), encoder.cycles(),
                encoder.frames(), static_cast<double>(page.size()) / 1e6);
    return broken ? 1 : 0;
  }

  const std::string chromium = findChromium(o.chromium);
  if (chromium.empty()) {
    std::cerr
        << "roost-view: --png and --heatmap need chromium (install it with scripts/setup, or name it with "
           "--chromium or ROOST_CHROMIUM)\n";
    return 1;
  }
  Screenshot shot;
  if (std::sscanf(o.size.c_str(), "%dx%d", &shot.width, &shot.height) != 2 || shot.width < 100 ||
      shot.height < 100) {
    std::cerr << "roost-view: --size must be WIDTHxHEIGHT, at least 100x100\n";
    return 2;
  }
  shot.fragment = "shot=1";
  if (o.pngTime) shot.fragment += "&t=" + std::to_string(*o.pngTime);
  if (!o.heatmap.empty()) shot.fragment += "&heatmap=" + fragmentSafe(o.heatmap);
  if (!o.select.empty()) shot.fragment += "&select=" + fragmentSafe(o.select);
  shot.output =
      o.output.empty() ? fs::path(o.heatmap.empty() ? "frame.png" : "heatmap.png") : fs::path(o.output);
  char dir[] = "/tmp/roost-view-page-XXXXXX";
  if (!::mkdtemp(dir)) throw std::runtime_error("cannot make a temporary folder");
  shot.page = fs::path(dir) / "match.html";
  writeFile(shot.page, page);
  try {
    takeScreenshot(chromium, shot);
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  std::printf("roost-view: %s\n", shot.output.c_str());
  return broken ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"roost-view: a self-contained HTML page that plays a roost-server game log back"};
  app.add_option("game", o.game, "the game log (roost-server --log)")->required();
  app.add_option("--agents", o.agents, "a folder of belief logs (roost-agent --belief-log), *.jsonl");
  app.add_option("-o,--output", o.output, "the page (default GAME.html), or the PNG with --png/--heatmap");
  app.add_option("--png", o.pngTime, "render the moment at simulation time TIME (s) to a PNG");
  app.add_option("--heatmap", o.heatmap, "render where TEAM (left, right or a team name) was over the match");
  app.add_option("--select", o.select, "with --png: the robot whose beliefs to show, e.g. left3");
  app.add_option("--stride", o.stride, "keep every Nth cycle as a frame (default 2)")
      ->check(CLI::Range(1, 100));
  app.add_option("--size", o.size, "with --png/--heatmap: picture size WIDTHxHEIGHT (default 1200x840)");
  app.add_option("--chromium", o.chromium, "the chromium binary for --png/--heatmap");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "roost-view: " << e.what() << "\n";
    return 1;
  }
}
