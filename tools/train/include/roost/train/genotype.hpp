#pragma once
// The genotype: for each gene-carrying joint and each of the N sinusoid terms, the amplitude A (deg), the
// frequency f (Hz, w = 2 pi f), the phase theta (deg) and the offset C (deg), in that order: 6 joints x 2
// terms x 4 = the 48 genes of BATS. Bounds come from the joint table: C_k in [min, max] / N (so the summed
// offset stays inside the stops), A_k in [0, (max - min) / 2], f in the configured band, theta in
// [-180, 180] (wrapped, not clipped), and sum_k A_k w_k at most speed_factor times the joint's maximum speed
// (the amplitudes are scaled down together when a gene set asks for more). Tied frequencies (shared,
// harmonic) are copied from the first joint's genes.

#include <cstddef>
#include <vector>

#include "roost/robot/joints.hpp"
#include "roost/sim/rng.hpp"
#include "roost/train/config.hpp"

namespace roost::train {

struct Term {
  double amp = 0;     // deg
  double freq = 0;    // Hz
  double phase = 0;   // deg
  double offset = 0;  // deg
};

struct JointTerms {
  robot::JointId joint;
  std::vector<Term> terms;
};

using Genes = std::vector<double>;

enum class GeneKind : std::uint8_t { kAmp, kFreq, kPhase, kOffset };

struct GeneSpec {
  robot::JointId joint;
  int term = 0;
  GeneKind kind = GeneKind::kAmp;
  double lo = 0;
  double hi = 0;
};

class GeneLayout {
 public:
  explicit GeneLayout(const GenotypeConfig& config);

  std::size_t size() const { return genes_.size(); }
  const std::vector<GeneSpec>& genes() const { return genes_; }
  // The joints whose terms are genes (with symmetry, the left ones only).
  const std::vector<robot::JointId>& carriers() const { return carriers_; }
  int terms() const { return terms_; }
  bool symmetric() const { return symmetric_; }

  // Into the bounds: phases wrapped, the rest clipped, amplitudes scaled to the speed limit. NaN genes
  // become the middle of their range.
  void repair(Genes& g) const;
  bool inBounds(const Genes& g) const;
  Genes random(sim::Rng& rng) const;

  // Every driven joint's terms (the mirrored ones too with symmetry), in the order of the config's list.
  std::vector<JointTerms> expand(const Genes& g) const;
  // The genes closest to the given terms (a seed gait): per carrier the N largest terms, the summed
  // offset split evenly; then repaired. Joints absent from `terms` get amplitude 0 and a mid offset.
  Genes fromTerms(const std::vector<JointTerms>& terms) const;

 private:
  std::vector<robot::JointId> joints_;
  std::vector<robot::JointId> carriers_;
  std::vector<GeneSpec> genes_;
  int terms_ = 2;
  bool symmetric_ = false;
  GenotypeConfig::Frequency frequency_ = GenotypeConfig::Frequency::kFree;
  double speedFactor_ = 2.0;
};

// Phase in degrees wrapped into [-180, 180).
double wrapDegrees(double deg);

}  // namespace roost::train
