#include "roost/strategy/shared_board.hpp"

#include <algorithm>
#include <cmath>

namespace roost::strategy {

void SharedBoard::hear(const world::TeamMessage& message, double time) {
  if (message.unum < 1 || message.unum > 11 || !std::isfinite(time)) return;
  entries_[static_cast<std::size_t>(message.unum)] = Entry{message, time};
}

void SharedBoard::clear() {
  for (auto& e : entries_)
    e.reset();
}

Situation SharedBoard::situation(double now, protocol::PlayMode mode, protocol::Side side) const {
  Situation s;
  s.time = now;
  s.mode = mode;
  s.side = side;
  const Entry* ballFrom = nullptr;
  double ballSeenAt = 0;
  for (int unum = 1; unum <= 11; ++unum) {
    const auto& e = entries_[static_cast<std::size_t>(unum)];
    if (!e || now - e->heard > params_.maxAge) continue;
    s.teammates.push_back({unum, e->message.pose.position, e->message.fallen});
    if (!e->message.ball) continue;
    // The message was said one cycle before it was heard; the ball was seen `age` before that.
    const double seenAt = e->heard - 0.02 - e->message.ball->age;
    // Freshest sighting wins; then the smaller spread; then the lower number (the loop order).
    const bool better =
        !ballFrom || seenAt > ballSeenAt + 1e-9 ||
        (std::abs(seenAt - ballSeenAt) <= 1e-9 && e->message.ball->sigma < ballFrom->message.ball->sigma);
    if (better) {
      ballFrom = &*e;
      ballSeenAt = seenAt;
    }
  }
  if (ballFrom && now - ballSeenAt <= params_.maxBallAge) {
    const auto& b = *ballFrom->message.ball;
    const double dt = std::clamp(now - ballSeenAt, 0.0, 1.0);
    BallInfo ball;
    ball.position = b.position + b.velocity * dt;
    ball.velocity = b.velocity;
    ball.position.x() = std::clamp(ball.position.x(), -s.fieldHalfLength, s.fieldHalfLength);
    ball.position.y() = std::clamp(ball.position.y(), -s.fieldHalfWidth, s.fieldHalfWidth);
    s.ball = ball;
  }
  return s;
}

}  // namespace roost::strategy
