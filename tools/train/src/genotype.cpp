#include "roost/train/genotype.hpp"

#include <algorithm>
#include <cmath>

namespace roost::train {

namespace {

constexpr std::size_t kGenesPerTerm = 4;

double maxSpeedDeg(robot::JointId id) {
  return robot::radToDeg(robot::joint(id).maxSpeed);
}

}  // namespace

double wrapDegrees(double deg) {
  double d = std::fmod(deg + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

GeneLayout::GeneLayout(const GenotypeConfig& config)
    : joints_(config.joints),
      terms_(config.terms),
      symmetric_(config.symmetric),
      frequency_(config.frequency),
      speedFactor_(config.speedFactor) {
  for (auto id : joints_) {
    if (symmetric_) {
      const auto m = robot::mirrorJoint(id);
      if (std::find(carriers_.begin(), carriers_.end(), m) != carriers_.end()) continue;
    }
    carriers_.push_back(id);
  }
  for (auto id : carriers_) {
    const auto& j = robot::joint(id);
    for (int k = 0; k < terms_; ++k) {
      genes_.push_back({id, k, GeneKind::kAmp, 0, (j.maxDeg - j.minDeg) / 2});
      genes_.push_back({id, k, GeneKind::kFreq, config.freqMin, config.freqMax});
      genes_.push_back({id, k, GeneKind::kPhase, -180, 180});
      genes_.push_back({id, k, GeneKind::kOffset, j.minDeg / terms_, j.maxDeg / terms_});
    }
  }
  // Harmonic: the highest term runs at N times the first one, so the first stays below freq_max / N.
  if (frequency_ == GenotypeConfig::Frequency::kHarmonic && !genes_.empty()) {
    genes_[1].hi = std::max(genes_[1].lo, config.freqMax / terms_);
  }
}

void GeneLayout::repair(Genes& g) const {
  g.resize(genes_.size(), 0.0);
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    const auto& s = genes_[i];
    if (!std::isfinite(g[i])) g[i] = (s.lo + s.hi) / 2;
    g[i] = s.kind == GeneKind::kPhase ? wrapDegrees(g[i]) : std::clamp(g[i], s.lo, s.hi);
  }
  const std::size_t perJoint = kGenesPerTerm * static_cast<std::size_t>(terms_);
  // Tied frequencies: from the first carrier's term k (shared) or k + 1 times its first term (harmonic).
  if (frequency_ != GenotypeConfig::Frequency::kFree) {
    const bool shared = frequency_ == GenotypeConfig::Frequency::kShared;
    for (std::size_t c = 0; c < carriers_.size(); ++c) {
      for (int k = 0; k < terms_; ++k) {
        if (c == 0 && (k == 0 || shared)) continue;
        const std::size_t own = kGenesPerTerm * static_cast<std::size_t>(k) + 1;
        const double f = shared ? g[own] : g[1] * (k + 1);
        g[c * perJoint + own] = std::clamp(f, genes_[own].lo, genes_[own].hi);
      }
    }
  }
  // sum_k A_k * 2 pi f_k (deg/s) within the joint's speed limit (times the factor).
  for (std::size_t c = 0; c < carriers_.size(); ++c) {
    const std::size_t base = c * perJoint;
    double speed = 0;
    for (int k = 0; k < terms_; ++k) {
      const std::size_t t = base + kGenesPerTerm * static_cast<std::size_t>(k);
      speed += g[t] * 2 * robot::kPi * g[t + 1];
    }
    const double limit = speedFactor_ * maxSpeedDeg(carriers_[c]);
    if (speed > limit) {
      for (int k = 0; k < terms_; ++k)
        g[base + kGenesPerTerm * static_cast<std::size_t>(k)] *= limit / speed;
    }
  }
}

bool GeneLayout::inBounds(const Genes& g) const {
  if (g.size() != genes_.size()) return false;
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    if (!std::isfinite(g[i]) || g[i] < genes_[i].lo || g[i] > genes_[i].hi) return false;
  }
  const std::size_t perJoint = kGenesPerTerm * static_cast<std::size_t>(terms_);
  for (std::size_t c = 0; c < carriers_.size(); ++c) {
    double speed = 0;
    for (int k = 0; k < terms_; ++k) {
      const std::size_t t = c * perJoint + kGenesPerTerm * static_cast<std::size_t>(k);
      speed += g[t] * 2 * robot::kPi * g[t + 1];
    }
    if (speed > speedFactor_ * maxSpeedDeg(carriers_[c]) * (1 + 1e-12)) return false;
  }
  return true;
}

Genes GeneLayout::random(sim::Rng& rng) const {
  Genes g(genes_.size());
  for (std::size_t i = 0; i < genes_.size(); ++i)
    g[i] = rng.uniform(genes_[i].lo, genes_[i].hi);
  repair(g);
  return g;
}

std::vector<JointTerms> GeneLayout::expand(const Genes& g) const {
  const std::size_t perJoint = kGenesPerTerm * static_cast<std::size_t>(terms_);
  auto termsOf = [&](std::size_t c) {
    std::vector<Term> out;
    for (int k = 0; k < terms_; ++k) {
      const std::size_t t = c * perJoint + kGenesPerTerm * static_cast<std::size_t>(k);
      out.push_back({g[t], g[t + 1], g[t + 2], g[t + 3]});
    }
    return out;
  };
  std::vector<JointTerms> out;
  for (auto id : joints_) {
    const auto it = std::find(carriers_.begin(), carriers_.end(), id);
    if (it != carriers_.end()) {
      out.push_back({id, termsOf(static_cast<std::size_t>(it - carriers_.begin()))});
      continue;
    }
    // A mirrored joint: its carrier's terms half a period of the first term later, roll/yaw signs flipped.
    const auto m = robot::mirrorJoint(id);
    const auto c =
        static_cast<std::size_t>(std::find(carriers_.begin(), carriers_.end(), m) - carriers_.begin());
    auto terms = termsOf(c);
    const double sign = robot::mirrorSign(id);
    const double f1 = terms.front().freq;
    for (auto& t : terms) {
      t.amp *= sign;
      t.offset *= sign;
      t.phase = wrapDegrees(t.phase - (f1 > 0 ? 180.0 * t.freq / f1 : 180.0));
    }
    out.push_back({id, std::move(terms)});
  }
  return out;
}

Genes GeneLayout::fromTerms(const std::vector<JointTerms>& terms) const {
  Genes g(genes_.size());
  const std::size_t perJoint = kGenesPerTerm * static_cast<std::size_t>(terms_);
  for (std::size_t c = 0; c < carriers_.size(); ++c) {
    const auto& j = robot::joint(carriers_[c]);
    std::vector<Term> wave;
    double offset = (j.minDeg + j.maxDeg) / 2;
    for (const auto& jt : terms) {
      if (jt.joint != carriers_[c]) continue;
      offset = 0;
      for (const auto& t : jt.terms) {
        offset += t.offset;
        if (t.freq > 0 && t.amp != 0) wave.push_back(t);
      }
    }
    // A negative amplitude is a positive one half a cycle later.
    for (auto& t : wave) {
      if (t.amp < 0) {
        t.amp = -t.amp;
        t.phase = wrapDegrees(t.phase + 180);
      }
    }
    std::stable_sort(wave.begin(), wave.end(), [](const Term& a, const Term& b) { return a.amp > b.amp; });
    for (int k = 0; k < terms_; ++k) {
      const std::size_t t = c * perJoint + kGenesPerTerm * static_cast<std::size_t>(k);
      const auto uk = static_cast<std::size_t>(k);
      if (uk < wave.size()) {
        g[t] = wave[uk].amp;
        g[t + 1] = wave[uk].freq;
        g[t + 2] = wave[uk].phase;
      } else {
        g[t] = 0;
        g[t + 1] = wave.empty() ? genes_[t + 1].lo : wave.front().freq;
        g[t + 2] = 0;
      }
      g[t + 3] = offset / terms_;
    }
  }
  repair(g);
  return g;
}

}  // namespace roost::train
