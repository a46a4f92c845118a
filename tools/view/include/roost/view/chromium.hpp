#pragma once
// Renders a viewer page to a PNG with headless Chromium (the page's own drawing, at a moment or as a
// heatmap).

#include <filesystem>
#include <string>

namespace roost::view {

// The chromium binary: `preferred` if not empty, else $ROOST_CHROMIUM, else chromium, chromium-browser or
// google-chrome from PATH. Empty when none is found.
std::string findChromium(const std::string& preferred = "");

struct Screenshot {
  std::filesystem::path page;  // the HTML file
  std::string fragment;        // the page's URL fragment, e.g. "t=12.5&shot=1"
  int width = 1200, height = 840;
  std::filesystem::path output;
};

// Runs chromium --headless --screenshot; throws std::runtime_error with chromium's output when it fails.
void takeScreenshot(const std::string& chromium, const Screenshot& shot);

}  // namespace roost::view
