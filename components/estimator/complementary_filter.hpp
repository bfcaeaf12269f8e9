#pragma once
// Position and velocity by the thesis's complementary filter (Part I, section VI-A, eq. 4),
// attitude by AttitudeFilter.
// No DDS: Eigen and the standard library only; the node does the topics.
//
// Model, eq. 4a, read as the hover-thrust model of eq. 1: the thrust along -z_B is assumed to
// hold the vehicle's weight, T/m = g / cos(tilt), so
//   a_W = -(g / (z_B . e_z)) z_B + g e_z - (Cd/m) v_W,     z_B = R_WB e_z (body down axis in NED).
// Level hover gives a_W = 0; pitch theta gives the horizontal g tan(theta) of eq. 1; the vertical
// is -(Cd/m) v_z (altitude held). The paper's "g z_B R_E|B" is this thrust term; read literally
// (+g z_B) it would not cancel gravity, so it cannot be what was flown.
//
// Prediction at every IMU sample (512 Hz), eq. 4b/4c without the measurement:
//   v <- v + a dt,   p <- p + v dt.
// Correction at every accepted mocap sample, at the sample's stamp t_m (not at arrival):
//   v(t_m) <- alpha_v v(t_m) + (1 - alpha_v) v_mocap,   p(t_m) <- alpha_p p(t_m) + (1 - alpha_p) p_mocap,
// where v_mocap = (p_k - p_{k-1}) / (t_k - t_{k-1}) from the last two accepted samples. That
// difference is the mean velocity over the interval, so (velocity_at_midpoint) it is compared with
// the estimate at the interval's midpoint. The state at t_m is read (interpolated) from a history
// of the last history_s seconds; the correction (dp, dv) made there is carried to every later
// history entry and to the current state exactly as the model carries it: the drag term is linear
// in v, so dv decays as exp(-k tau) and adds dv (1 - exp(-k tau)) / k to the position (k = Cd/m).
// Samples newer than the newest IMU sample are applied at the current state; samples older than
// the history are turned away by the gate (MocapResult::TooLate), so a late sample is either
// applied where it belongs or not at all.
//
// Heading: yaw(t_m) from the history is compared with the sample's yaw; 1 - alpha_heading of the
// difference rotates the current attitude about the vertical.

#include "components/estimator/attitude_filter.hpp"
#include "components/estimator/estimator.hpp"

#include <deque>

namespace swiftlet::estimator {

class ComplementaryFilter final : public Estimator {
 public:
  ComplementaryFilter(const ComplementaryParams& params, const VehicleModel& model);

  void predict(const ImuInput& imu, double dt_s) override;
  void correct(const MocapInput& mocap) override;
  void reinitialize(const MocapInput& mocap) override;
  FilterState state() const override;
  const char* name() const override { return "complementary"; }

  /// The eq. 4a model acceleration (m/s^2, NED) at attitude q_WB and velocity v_WB_W.
  Eigen::Vector3d model_acceleration(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& v_WB_W) const;
  /// Entries in the state history.
  std::size_t history_size() const { return history_.size(); }

 private:
  struct Entry {
    std::int64_t stamp_ns;
    Eigen::Vector3d p_WB;
    Eigen::Vector3d v_WB_W;
    double yaw_rad;
  };

  Entry at(std::int64_t stamp_ns) const;
  void apply(std::int64_t stamp_ns, const Eigen::Vector3d& dp, const Eigen::Vector3d& dv, double dyaw);
  void push_history();

  ComplementaryParams params_;
  VehicleModel model_;
  double k_drag_;        // 1/s, Cd/m
  double min_cos_tilt_;  // -, cos(max_tilt)
  AttitudeFilter attitude_;
  FilterState s_;
  Eigen::Vector3d v_prev_{Eigen::Vector3d::Zero()};   // m/s, velocity at the end of the previous predict
  Eigen::Vector3d a_ref_W_{Eigen::Vector3d::Zero()};  // m/s^2, filtered acceleration of the estimate
  std::deque<Entry> history_;
  bool have_prev_sample_ = false;
  std::int64_t prev_sample_ns_ = 0;
  Eigen::Vector3d prev_sample_p_{Eigen::Vector3d::Zero()};
};

}  // namespace swiftlet::estimator
