#pragma once
// The decoded samples of a recording that metrics, plots and exports need.
// No DDS participant: it reads and writes files only.

#include "common/messages.hpp"
#include "components/recorder/recording.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace swiftlet::report {

template <class T>
struct Stamped {
  std::int64_t stamp_ns;
  std::int64_t recv_ns;
  T msg;
  std::int64_t source_ns = 0;  // ns, the writer's system clock at write(); 0 unknown
};

struct RunData {
  std::map<std::string, std::string> meta;
  std::vector<recorder::Recording::Event> events;
  std::vector<Stamped<msg::GroundTruth>> truth;
  std::vector<Stamped<msg::GuidanceStatus>> status;
  std::vector<Stamped<msg::AttitudeSetpoint>> setpoints;
  std::vector<Stamped<msg::StateEstimate>> estimates;
  std::vector<Stamped<msg::MotorCommand>> motors;
  std::vector<Stamped<msg::MocapPose>> mocap;
  std::vector<msg::Flightplan> flightplans;
  /// Per topic, (seq, stamp_ns, recv_ns) of every sample.
  struct SampleInfo {
    std::uint64_t seq;
    std::int64_t stamp_ns;
    std::int64_t recv_ns;
  };
  std::map<std::string, std::vector<SampleInfo>> samples;
  std::int64_t t0_ns = 0;  // first truth stamp: time zero of the run
  bool lockstep() const;
};

/// Reads a recording; samples that do not decode are counted in `undecodable`.
RunData load_run(const recorder::Recording& rec, std::uint64_t* undecodable = nullptr);

}  // namespace swiftlet::report
