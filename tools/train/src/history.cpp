#include "roost/train/history.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace roost::train {

std::string csvText(const std::vector<GenerationStats>& history) {
  std::string out =
      "generation,best,mean,worst,best_progress,best_drift,fall_rate,sim_seconds,wall_seconds\n";
  for (const auto& s : history) {
    out += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{:.1f},{:.2f}\n", s.generation, s.best,
                       s.mean, s.worst, s.bestProgress, s.bestDrift, s.fallRate, s.simSeconds, s.wallSeconds);
  }
  return out;
}

std::string svgPlot(const std::vector<GenerationStats>& history, const std::string& title) {
  constexpr double kW = 720, kH = 420, kLeft = 60, kRight = 20, kTop = 40, kBottom = 50;
  double lo = 0, hi = 1;
  if (!history.empty()) {
    lo = hi = history.front().best;
    for (const auto& s : history) {
      for (double v : {s.best, s.mean}) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (hi - lo < 1e-9) hi = lo + 1;
  const double pad = (hi - lo) * 0.05;
  lo -= pad;
  hi += pad;
  const int last = history.empty() ? 1 : std::max(1, history.back().generation);
  auto px = [&](double g) { return kLeft + (kW - kLeft - kRight) * g / last; };
  auto py = [&](double v) { return kTop + (kH - kTop - kBottom) * (hi - v) / (hi - lo); };
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" font-size=\"15\">{3}</text>\n",
      kW, kH, kLeft, title);
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n",
                     kLeft, kTop, kW - kLeft - kRight, kH - kTop - kBottom);
  for (int i = 0; i <= 5; ++i) {
    const double v = lo + (hi - lo) * i / 5;
    out += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.2f}</text>\n", kLeft - 6,
                       py(v) + 4, v);
    const double g = last * i / 5.0;
    out += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:.0f}</text>\n", px(g),
                       kH - kBottom + 18, g);
  }
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">generation</text>\n", (kW + kLeft) / 2,
                     kH - 12);
  auto line = [&](auto field, const char* colour) {
    std::string pts;
    for (const auto& s : history) {
      const double v = field(s);
      if (std::isfinite(v)) pts += fmt::format("{:.1f},{:.1f} ", px(s.generation), py(v));
    }
    return fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" points=\"{}\"/>\n", colour,
                       pts);
  };
  out += line([](const GenerationStats& s) { return s.best; }, "#c0392b");
  out += line([](const GenerationStats& s) { return s.mean; }, "#2471a3");
  out += fmt::format(
      "<text x=\"{0}\" y=\"{1}\" fill=\"#c0392b\">best</text><text x=\"{0}\" y=\"{2}\" "
      "fill=\"#2471a3\">mean</text>\n",
      kLeft + 10, kTop + 16, kTop + 32);
  out += "</svg>\n";
  return out;
}

void writeFileAtomic(const std::filesystem::path& path, const std::string& text) {
  auto tmp = path;
  tmp += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot replace: " + ec.message());
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace roost::train
