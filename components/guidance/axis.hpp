#pragma once
// The critical axis: the leg-frame axis with the larger position error (thesis Part I section III),
// with hysteresis so that it does not chatter while the two errors are close.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <cmath>
#include <optional>

#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

/// The axis with the larger |error|; the previous axis is kept unless the other error exceeds
/// it by more than hysteresis_m (m).
inline Axis select_critical_axis(double error_x_m, double error_y_m, std::optional<Axis> previous,
                                 double hysteresis_m) {
  const double ax = std::abs(error_x_m);
  const double ay = std::abs(error_y_m);
  if (!previous) return ay > ax ? Axis::Y : Axis::X;
  if (*previous == Axis::X) return ay > ax + hysteresis_m ? Axis::Y : Axis::X;
  return ax > ay + hysteresis_m ? Axis::X : Axis::Y;
}

}  // namespace swiftlet::guidance
