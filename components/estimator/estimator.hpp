#pragma once
// The estimator interface. StateEstimator gates inputs and owns one of these, chosen by
// EstimatorParams::type, so that another filter (a Kalman filter with latency compensation, say)
// can replace the complementary one by configuration.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/estimator/estimator_params.hpp"
#include "components/estimator/estimator_types.hpp"

#include <memory>

namespace swiftlet::estimator {

class Estimator {
 public:
  virtual ~Estimator() = default;

  /// Propagates by dt_s (s, already clamped) with one IMU sample. The first call only
  /// initializes roll and pitch from the accelerometer and sets the stamp.
  virtual void predict(const ImuInput& imu, double dt_s) = 0;
  /// Corrects with an accepted mocap sample at its stamp.
  virtual void correct(const MocapInput& mocap) = 0;
  /// Takes position and heading from the sample outright: the first sample, or the first after
  /// an outage.
  virtual void reinitialize(const MocapInput& mocap) = 0;
  virtual FilterState state() const = 0;
  virtual const char* name() const = 0;
};

/// The estimator named by p.type; throws std::invalid_argument for an unknown type.
std::unique_ptr<Estimator> make_estimator(const EstimatorParams& p, const VehicleModel& model);

}  // namespace swiftlet::estimator
