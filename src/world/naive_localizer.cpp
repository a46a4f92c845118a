#include "roost/world/naive_localizer.hpp"

namespace roost::world {

bool NaiveLocalizer::update(const std::vector<LandmarkSighting>& landmarks, const Field& field,
                            const MeasurementNoise& noise) {
  auto fix = triangulate(landmarks, field, noise);
  if (!fix) return false;
  estimate_ = *fix;
  return true;
}

}  // namespace roost::world
