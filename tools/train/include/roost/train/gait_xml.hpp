#pragma once
// Between the trainer's sinusoid terms and conf/gaits/*.xml (the motion module's format, docs/motion.md),
// so that what is evaluated and what the agent loads are the same text through the same loader.
//
// A trained gait is written as: a base pattern holding each driven joint at the rest posture (so a zero
// request stands still), plus one request pattern (vx, vy or omega by the task, scale "positive") with
// the terms relative to rest; at full request the targets are exactly the terms. <rate> makes the
// request go from 0 to full in `startTime` s.

#include <string>
#include <vector>

#include "roost/motion/gait.hpp"
#include "roost/train/config.hpp"
#include "roost/train/genotype.hpp"

namespace roost::train {

struct GaitDescription {
  std::string name = "evolved";
  std::string comment;  // written as an XML comment at the top (no "--")
  double frequency = 2.0;
  motion::GaitInput input = motion::GaitInput::kVx;
  double speed = 0.8;  // the request at full amplitude, m/s or rad/s
  double startTime = 0.5;
  std::vector<JointTerms> joints;
};

motion::GaitInput taskInput(Task task);

std::string gaitXml(const GaitDescription& gait);

// The gait's targets at full request on `input` (the other components 0) as terms per driven joint, in
// degrees and Hz: terms of one frequency are summed into one (phasors), constant parts are summed into
// the first term's offset. Joints only some patterns drive get the rest posture as their base.
std::vector<JointTerms> collapseGait(const motion::Gait& gait, motion::GaitInput input);

}  // namespace roost::train
