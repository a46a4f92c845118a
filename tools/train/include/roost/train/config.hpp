#pragma once
// The trainer's settings (conf/train.xml, schema in docs/train.md). Every setting has a default; the
// defaults are the BATS values where BATS fixed them (200 individuals, tournament of 2, Gaussian mutation,
// 2 sinusoid terms over the hip, knee and ankle pitch joints). Errors name the file and line.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "roost/robot/joints.hpp"

namespace roost::train {

// A bad config file: "FILE:LINE: what".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + what) {}
};

// What the fitness measures. Each task drives the genotype as one request pattern of the gait (forward,
// curve and kick: vx; sideways: vy; turning: omega) at full request.
enum class Task : std::uint8_t { kForward, kSideways, kTurning, kCurve, kKick };

std::string_view taskName(Task task);

struct GenotypeConfig {
  std::vector<robot::JointId> joints;  // default llj3 llj4 llj5 rlj3 rlj4 rlj5
  int terms = 2;                       // N in sum_k A_k sin(w_k t + theta_k) + C_k
  // Right leg = left leg half a period (of the first term) later: only the left joints carry genes.
  bool symmetric = false;
  double freqMin = 0.25;  // Hz, bounds of every w_k / 2 pi
  double freqMax = 4.0;
  // free: every term of every joint has its own frequency (BATS); shared: term k has one frequency for
  // all joints (the first joint's gene); harmonic: term k runs at k times the first joint's first term.
  // The genes stay the same 4 per term either way; the tied frequency genes are overwritten.
  enum class Frequency : std::uint8_t { kFree, kShared, kHarmonic };
  Frequency frequency = Frequency::kFree;
  // sum_k A_k w_k may reach this multiple of the joint's maximum speed. The targets are followed by a
  // proportional controller (gain 10/s) that lags them: at 2 Hz a joint reaches about 60 % of the target's
  // amplitude, so targets up to twice the limit still move the joint within it.
  double speedFactor = 2.0;
};

struct GaConfig {
  std::uint64_t seed = 1;
  int population = 200;
  int generations = 100;
  int tournament = 2;
  int elitism = 0;              // best individuals copied unchanged into the next generation
  double crossoverRate = 0.0;   // probability that a child is a uniform crossover of two parents
  double mutationRate = 0.1;    // probability per gene of a Gaussian step
  double mutationSigma = 0.05;  // step sigma as a fraction of the gene's range
};

struct InitConfig {
  // Empty: the first generation is uniform random within the bounds. Otherwise a gait file (relative to
  // the config file's folder): individual 0 is that gait collapsed to the genotype at full request, the
  // others are it mutated with `sigma` on every gene.
  std::filesystem::path seedGait;
  double sigma = 0.05;
  // With a seed gait: the seed's joints outside the genotype (hip roll sway, ...) are kept, fixed.
  bool keepOtherJoints = true;
};

struct FitnessConfig {
  Task task = Task::kForward;
  double duration = 10;  // s of walking measured
  double settle = 0.5;   // s standing before the walk starts (not measured)
  int trials = 2;        // simulations per individual, each with its own seed
  bool noise = true;     // the simulator's noise: beam position and heading (and vision, unused)
  int robotType = 0;
  double fallHeight = 0.25;  // m: the torso centre below this is a fall (the evaluation stops)
  double fallPenalty = 5;    // subtracted once on a fall
  double driftCost = 0.5;    // per metre off the task's line (sideways for forward, ...)
  double radius = 2;         // m, the curve task's radius (left turn)
  double startTime = 0.5;    // s for the request to go from 0 to full (the gait's <rate>)
  double gain = 8;           // joint controller gain (1/s): conf/agent.xml's <controller gain>
};

struct OutputConfig {
  std::string gaitName = "evolved";
  double nominalSpeed = 0.8;  // the gait's <speed> while evolving (m/s or rad/s), at which it is full
  double frequency = 2.0;     // the gait's frequency attribute (only informative: terms carry freq)
};

struct TrainConfig {
  std::filesystem::path source;  // the file it was read from (empty for defaults)
  GenotypeConfig genotype;
  GaConfig ga;
  InitConfig init;
  FitnessConfig fitness;
  OutputConfig output;
};

TrainConfig defaultTrainConfig();
// Throws ConfigError.
TrainConfig parseTrainConfig(std::string_view xml, const std::string& sourceName,
                             const std::filesystem::path& baseDir);
TrainConfig loadTrainConfig(const std::filesystem::path& path);

}  // namespace roost::train
