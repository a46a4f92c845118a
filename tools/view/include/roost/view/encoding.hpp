#pragma once
// The compact form of a match that the viewer page reads (docs/view.md): every `stride`-th cycle as a frame,
// positions quantised to millimetres and headings to hundredths of a degree in little-endian int16 arrays,
// base64 encoded; play modes, scores and events as lists of changes with their exact times.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "roost/view/belief_log.hpp"
#include "roost/view/game_log.hpp"

namespace roost::view {

std::string base64(std::span<const std::uint8_t> bytes);
std::vector<std::uint8_t> unbase64(const std::string& text);  // throws std::invalid_argument

// Value written for a number that is missing or not finite.
constexpr std::int16_t kMissing = INT16_MIN;
// Metres to int16 millimetres (clamped to +-32.767 m), kMissing for NaN.
std::int16_t quantiseMetres(double m);
// Degrees to int16 hundredths in (-180, 180], kMissing for NaN.
std::int16_t quantiseDegrees(double deg);

constexpr int kBeliefValues = 10;  // x, y, heading, sd x, sd y, sd heading, ball x, ball y, ball age, fallen

class MatchEncoder {
 public:
  explicit MatchEncoder(std::string source, int stride = 2);

  void add(const Cycle& cycle);
  // After every cycle: aligns the beliefs to the frames by time.
  void addBeliefs(const BeliefTrack& track);
  void addProblem(const std::string& message) { problems_.push_back(message); }

  std::size_t frames() const { return times_.size(); }
  std::size_t cycles() const { return cycles_; }
  // The data object the page reads.
  nlohmann::json finish() const;

 private:
  struct Slot {
    std::string side;
    int unum;
    int type;
    std::vector<std::int16_t> pose;   // x, y, heading per frame
    std::vector<std::uint8_t> flags;  // bit 0 present, bit 1 fallen
  };
  Slot& slot(const RobotState& robot);

  std::string source_;
  int stride_;
  std::size_t cycles_ = 0;
  std::vector<std::int32_t> times_, gameTimes_;  // centiseconds
  std::vector<std::int16_t> ball_;
  std::vector<Slot> slots_;
  std::map<std::pair<std::string, int>, std::size_t> slotIndex_;
  std::unordered_map<long, std::size_t> frameAt_;  // centiseconds -> frame
  std::map<std::string, std::string> teams_;
  nlohmann::json modes_ = nlohmann::json::array(), scores_ = nlohmann::json::array(),
                 events_ = nlohmann::json::array(), beliefs_ = nlohmann::json::array();
  std::vector<std::string> problems_;
  std::string lastMode_;
  int lastLeft_ = -1, lastRight_ = -1;
};

}  // namespace roost::view
