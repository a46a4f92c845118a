#include "roost/strategy/team_strategy.hpp"

#include <algorithm>
#include <cmath>

namespace roost::strategy {

std::string_view playEndName(PlayEnd e) {
  switch (e) {
    case PlayEnd::kNone:
      return "none";
    case PlayEnd::kSucceeded:
      return "succeeded";
    case PlayEnd::kFailed:
      return "failed";
    case PlayEnd::kTimedOut:
      return "timed out";
    case PlayEnd::kAborted:
      return "aborted";
    case PlayEnd::kRemoved:
      return "removed from the playbook";
  }
  return "none";
}

const Play* choosePlay(const std::vector<Play>& plays, const Facts& facts, const Play* exclude) {
  const Play* best = nullptr;
  bool bestFits = false;
  const Play* excluded = nullptr;
  for (const Play& p : plays) {
    if (!p.applicable.eval(facts)) continue;
    if (&p == exclude) {
      excluded = &p;
      continue;
    }
    const bool fits = p.attribute == facts.state;
    const bool better =
        !best || (fits && !bestFits) ||
        (fits == bestFits && (p.score > best->score || (p.score == best->score && p.name < best->name)));
    if (better) {
      best = &p;
      bestFits = fits;
    }
  }
  return best ? best : excluded;
}

TeamStrategy::TeamStrategy(StrategyConfig config, std::vector<Play> plays)
    : config_(std::move(config)), plays_(std::move(plays)), filter_(config_.gameState) {}

void TeamStrategy::endPlay(PlayEnd why, double now) {
  if (!decision_.play) return;
  decision_.notes.push_back("play " + decision_.play->name + " " + std::string(playEndName(why)) + " after " +
                            std::to_string(now - playStart_) + " s");
  lastEnd_ = why;
  decision_.play = nullptr;
  decision_.playState = nullptr;
}

void TeamStrategy::startPlay(const Play* play, double now) {
  decision_.play = play;
  playStart_ = now;
  decision_.notes.push_back("chose play " + play->name + " (" + std::string(gameStateName(play->attribute)) +
                            ", score " + std::to_string(play->score) + ") in state " +
                            std::string(gameStateName(decision_.state)));
  enterState(&play->states.front(), now, true);
}

void TeamStrategy::enterState(const PlayState* state, double now, bool freshPlay) {
  if (!freshPlay && decision_.playState)
    decision_.notes.push_back(decision_.play->name + ": " + decision_.playState->name + " -> " + state->name);
  decision_.playState = state;
  stateStart_ = now;
  matchPending_ = true;
}

void TeamStrategy::matchRoles(const Situation& situation) {
  if (!decision_.playState) {
    decision_.roles = {};
    return;
  }
  const RoleMatchItem& item = decision_.playState->match;
  // The server time is the same on every agent, so they all resync in the same cycle.
  const RoleHysteresis& h = config_.hysteresis;
  const double slot = h.resyncPeriod > 0 ? std::floor(situation.time / h.resyncPeriod) : 0;
  const bool resync = slot != resyncSlot_;
  resyncSlot_ = slot;
  auto matchAfresh = [&] {
    return resync ? matcher_.match(item, situation, config_.goalie)
                  : matcher_.rematch(decision_.roles, h, item, situation, config_.goalie);
  };
  switch (item.mode) {
    case MatchMode::kMatchAlways:
      decision_.roles = matchAfresh();
      break;
    case MatchMode::kMatchOnce:
      decision_.roles =
          matchPending_ ? matchAfresh() : matcher_.keep(decision_.roles, item, situation, config_.goalie);
      break;
    case MatchMode::kNoMatch:
      decision_.roles = matcher_.keep(decision_.roles, item, situation, config_.goalie);
      break;
  }
  matchPending_ = false;
}

const Decision& TeamStrategy::step(const Situation& situation) {
  decision_.notes.clear();
  const double now = situation.time;
  facts_.situation = &situation;
  facts_.observation = observe(situation, config_.gameState);
  filter_.step(decision_.play ? decision_.play->attribute : GameState::kStalemate, facts_.observation);
  decision_.state = facts_.state = filter_.state();

  const Play* ended = nullptr;
  if (decision_.play) {
    facts_.playTime = now - playStart_;
    facts_.stateTime = now - stateStart_;
    const Play* play = decision_.play;
    if (facts_.playTime >= play->timeout) {
      endPlay(PlayEnd::kTimedOut, now);
      ended = play;
    } else if (play->abort ? play->abort->eval(facts_) : !play->applicable.eval(facts_)) {
      endPlay(PlayEnd::kAborted, now);
    }
    if (decision_.play) {
      for (const SwitchRule& rule : decision_.playState->switches) {
        if (facts_.stateTime + 1e-9 < rule.after || !rule.when.eval(facts_)) continue;
        if (rule.to == "succeed" || rule.to == "fail") {
          endPlay(rule.to == "succeed" ? PlayEnd::kSucceeded : PlayEnd::kFailed, now);
          if (rule.to == "fail") ended = play;
        } else {
          enterState(play->state(rule.to), now, false);
        }
        break;
      }
    }
  }
  if (!decision_.play) {
    facts_.playTime = facts_.stateTime = 0;
    if (const Play* next = choosePlay(plays_, facts_, ended)) startPlay(next, now);
  }
  matchRoles(situation);
  return decision_;
}

void TeamStrategy::replacePlays(std::vector<Play> plays) {
  std::string playName, stateName;
  if (decision_.play) playName = decision_.play->name;
  if (decision_.playState) stateName = decision_.playState->name;
  plays_ = std::move(plays);
  decision_.play = nullptr;
  decision_.playState = nullptr;
  for (const Play& p : plays_) {
    if (p.name != playName) continue;
    decision_.play = &p;
    decision_.playState = p.state(stateName);
    if (!decision_.playState) enterState(&p.states.front(), stateStart_, true);
  }
  if (!playName.empty() && !decision_.play) {
    lastEnd_ = PlayEnd::kRemoved;
    decision_.notes.push_back("play " + playName + " " + std::string(playEndName(PlayEnd::kRemoved)));
  }
}

}  // namespace roost::strategy
