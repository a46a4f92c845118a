#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "roost/motion/gait_loader.hpp"
#include "roost/train/gait_xml.hpp"
#include "roost/train/genotype.hpp"

namespace {

using namespace roost::train;
using roost::robot::JointId;

GenotypeConfig bats() {
  return defaultTrainConfig().genotype;
}

std::size_t geneIndex(const GeneLayout& l, JointId j, int term, GeneKind kind) {
  for (std::size_t i = 0; i < l.size(); ++i) {
    const auto& g = l.genes()[i];
    if (g.joint == j && g.term == term && g.kind == kind) return i;
  }
  ADD_FAILURE() << "no such gene";
  return 0;
}

TEST(GeneLayout, FortyEightGenesWithBoundsFromTheJointTable) {
  const GeneLayout l(bats());
  EXPECT_EQ(l.size(), 48u);
  // Knee llj4: stops [-130, 1] deg.
  const auto& off = l.genes()[geneIndex(l, JointId::kLLeg4, 1, GeneKind::kOffset)];
  EXPECT_DOUBLE_EQ(off.lo, -65);
  EXPECT_DOUBLE_EQ(off.hi, 0.5);
  const auto& amp = l.genes()[geneIndex(l, JointId::kLLeg4, 0, GeneKind::kAmp)];
  EXPECT_DOUBLE_EQ(amp.lo, 0);
  EXPECT_DOUBLE_EQ(amp.hi, 65.5);
  const auto& f = l.genes()[geneIndex(l, JointId::kRLeg5, 0, GeneKind::kFreq)];
  EXPECT_DOUBLE_EQ(f.lo, 0.25);
  EXPECT_DOUBLE_EQ(f.hi, 4);
}

TEST(GeneLayout, RepairClipsWrapsAndRespectsTheSpeedLimit) {
  auto cfg = bats();
  cfg.speedFactor = 1.0;
  const GeneLayout l(cfg);
  Genes g(l.size(), 0.0);
  const auto a0 = geneIndex(l, JointId::kLLeg3, 0, GeneKind::kAmp);
  const auto f0 = geneIndex(l, JointId::kLLeg3, 0, GeneKind::kFreq);
  const auto p0 = geneIndex(l, JointId::kLLeg3, 0, GeneKind::kPhase);
  const auto c0 = geneIndex(l, JointId::kLLeg3, 0, GeneKind::kOffset);
  g[a0] = 60;     // 60 deg at 4 Hz = 1508 deg/s: far above 351.77
  g[f0] = 99;     // clipped to 4 Hz
  g[p0] = 190;    // wraps to -170
  g[c0] = -1000;  // clipped to -12.5
  g[geneIndex(l, JointId::kLLeg4, 1, GeneKind::kAmp)] = std::nan("");
  l.repair(g);
  EXPECT_TRUE(l.inBounds(g));
  EXPECT_DOUBLE_EQ(g[f0], 4);
  EXPECT_NEAR(g[p0], -170, 1e-12);
  EXPECT_DOUBLE_EQ(g[c0], -12.5);
  EXPECT_NEAR(g[a0] * 2 * M_PI * g[f0], 351.77, 1e-9);
  EXPECT_DOUBLE_EQ(g[geneIndex(l, JointId::kLLeg4, 1, GeneKind::kAmp)], 65.5 / 2);
}

TEST(GeneLayout, RandomIndividualsAreInBounds) {
  const GeneLayout l(bats());
  roost::sim::Rng rng(3);
  for (int i = 0; i < 200; ++i)
    EXPECT_TRUE(l.inBounds(l.random(rng)));
  Genes g(l.size(), 1e9);
  EXPECT_FALSE(l.inBounds(g));
}

TEST(GeneLayout, SymmetryMirrorsTheLeftLegHalfAPeriodLater) {
  auto cfg = bats();
  cfg.symmetric = true;
  const GeneLayout l(cfg);
  EXPECT_EQ(l.size(), 24u);
  roost::sim::Rng rng(5);
  const auto g = l.random(rng);
  const auto joints = l.expand(g);
  ASSERT_EQ(joints.size(), 6u);
  const auto& left = joints[0];
  const auto& right = joints[3];
  EXPECT_EQ(right.joint, JointId::kRLeg3);
  // target_r(t) == target_l(t - T/2), T the first term's period.
  const double half = 0.5 / left.terms[0].freq;
  auto value = [](const JointTerms& j, double t) {
    double v = 0;
    for (const auto& x : j.terms)
      v += x.amp * std::sin(2 * M_PI * x.freq * t + x.phase * M_PI / 180) + x.offset;
    return v;
  };
  for (double t = 0; t < 2; t += 0.07)
    EXPECT_NEAR(value(right, t + half), value(left, t), 1e-9);
}

TEST(GeneLayout, TiedFrequencies) {
  auto cfg = bats();
  cfg.frequency = GenotypeConfig::Frequency::kHarmonic;
  cfg.freqMax = 8;
  const GeneLayout l(cfg);
  roost::sim::Rng rng(8);
  const auto joints = l.expand(l.random(rng));
  const double f = joints[0].terms[0].freq;
  for (const auto& j : joints) {
    EXPECT_DOUBLE_EQ(j.terms[0].freq, f);
    EXPECT_DOUBLE_EQ(j.terms[1].freq, 2 * f);
  }
  cfg.frequency = GenotypeConfig::Frequency::kShared;
  const GeneLayout s(cfg);
  const auto shared = s.expand(s.random(rng));
  for (const auto& j : shared) {
    EXPECT_DOUBLE_EQ(j.terms[0].freq, shared[0].terms[0].freq);
    EXPECT_DOUBLE_EQ(j.terms[1].freq, shared[0].terms[1].freq);
  }
}

TEST(GaitXml, CollapsedOmniGaitMatchesTheGaitAtFullRequest) {
  const auto omni =
      roost::motion::loadGaitFile(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml");
  const auto terms = collapseGait(omni, roost::motion::GaitInput::kVx);
  roost::robot::JointArray expected{};
  for (double t = 0; t < 1.5; t += 0.05) {
    roost::motion::evaluateGait(omni, t, {1, 0, 0}, 1.0, expected);
    for (const auto& j : terms) {
      double v = 0;
      for (const auto& x : j.terms)
        v += x.amp * std::sin(2 * M_PI * x.freq * t + x.phase * M_PI / 180) + x.offset;
      EXPECT_NEAR(v * M_PI / 180, expected[roost::robot::index(j.joint)], 1e-9)
          << roost::robot::joint(j.joint).perceptor << " t=" << t;
    }
  }
}

TEST(GaitXml, WrittenGaitLoadsAndGivesTheTermsAtFullRequestAndRestAtZero) {
  const GeneLayout l(bats());
  roost::sim::Rng rng(11);
  const auto g = l.random(rng);
  GaitDescription d;
  d.name = "trained";
  d.joints = l.expand(g);
  const auto gait = roost::motion::parseGait(gaitXml(d), "trained.xml");
  EXPECT_EQ(gait.name, "trained");
  EXPECT_DOUBLE_EQ(gait.maxSpeed.vx, 0.8);
  roost::robot::JointArray at{};
  for (double t = 0; t < 1; t += 0.1) {
    roost::motion::evaluateGait(gait, t, {1, 0, 0}, 1.0, at);
    for (const auto& j : d.joints) {
      double v = 0;
      for (const auto& x : j.terms)
        v += x.amp * std::sin(2 * M_PI * x.freq * t + x.phase * M_PI / 180) + x.offset;
      EXPECT_NEAR(at[roost::robot::index(j.joint)], v * M_PI / 180, 1e-8);
    }
    roost::motion::evaluateGait(gait, t, {0, 0, 0}, 1.0, at);
    for (const auto& j : d.joints)
      EXPECT_NEAR(at[roost::robot::index(j.joint)], gait.rest[roost::robot::index(j.joint)], 1e-12);
  }
}

TEST(GaitXml, SeedGenesReproduceTheSeedWithinTheGenotype) {
  const auto omni =
      roost::motion::loadGaitFile(std::filesystem::path(ROOST_SOURCE_DIR) / "conf" / "gaits" / "omni.xml");
  auto cfg = bats();
  cfg.freqMax = 8;  // the hand gait's second harmonic is above the default 4 Hz
  const GeneLayout l(cfg);
  const auto terms = collapseGait(omni, roost::motion::GaitInput::kVx);
  const auto g = l.fromTerms(terms);
  EXPECT_TRUE(l.inBounds(g));
  // The knee llj4 lies well within every bound: its two largest terms and its offset come through as they
  // are.
  const auto knee = l.expand(g)[1];
  EXPECT_EQ(knee.joint, JointId::kLLeg4);
  const auto source = std::find_if(terms.begin(), terms.end(),
                                   [](const JointTerms& j) { return j.joint == JointId::kLLeg4; });
  ASSERT_NE(source, terms.end());
  ASSERT_GE(source->terms.size(), 2u);
  EXPECT_NEAR(knee.terms[0].amp, std::abs(source->terms[0].amp), 1e-9);
  EXPECT_NEAR(knee.terms[0].freq, source->terms[0].freq, 1e-12);
  EXPECT_NEAR(knee.terms[1].freq, source->terms[1].freq, 1e-12);
  double offset = 0;
  for (const auto& t : source->terms)
    offset += t.offset;
  EXPECT_NEAR(knee.terms[0].offset + knee.terms[1].offset, offset, 1e-9);
}

}  // namespace
