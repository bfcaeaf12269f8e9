#pragma once
// Guidance supervision: what the guidance node decides on each estimate before and after the
// controller runs (which estimate is fresh and new, when a flightplan starts, where a hot
// standby continues, the mission's waypoints, the untrusted-estimate hold and landing with its
// open-loop thrust, which controller flies). Eigen and the standard library only: no DDS, no
// clock; the node converts samples in and the Step out.

#include "components/guidance/controller.hpp"
#include "components/guidance/flightplan_check.hpp"
#include "components/guidance/mission.hpp"
#include "components/guidance/params.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace swiftlet::guidance {

/// What guidance does while the estimate is not trusted (a mocap outage): hold the position of
/// the estimate, then land; resume the flightplan if trust returns before the landing.
struct UntrustedParams {
  double land_after_s = 2.0;   // s of holding before landing
  double land_rate_mps = 0.5;  // m/s, drag-limited descent speed of the open-loop landing

  template <class V>
  void visit(V& v) {
    v.number("land_after_s", land_after_s, 0.0, 600.0, "s of position hold on an untrusted estimate before landing");
    v.number("land_rate_mps", land_rate_mps, 0.05, 5.0, "m/s, landing descent speed");
  }
};

struct SupervisorParams {
  GuidanceParams guidance;         // the controllers; guidance.controller flies legs that name none
  MissionParams mission;
  UntrustedParams untrusted;
  GeofenceParams geofence;         // flightplans are checked against it; in flight it is held inside
  double state_timeout_s = 0.1;    // s, an estimate older than this gives no command
  double peer_wait_s = 0.0;        // s, how long a first flightplan waits for a peer's progress; 0: never
};

/// One estimate as the supervisor needs it (the node copies StateEstimate into it).
struct SupervisedEstimate {
  std::int64_t stamp_ns = 0;      // ns, when it is valid (sim or system time)
  std::uint64_t seq = 0;          // -, its writer's sequence number
  std::string writer;             // the estimator that published it
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();     // m, NED
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();   // m/s, NED
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body FRD to world NED, as received (not normalized)
  bool position_trusted = true;   // false during a mocap outage
};

/// Progress another guidance reports on guidance/status (a hot standby flying the same plan).
struct PeerProgress {
  std::uint32_t plan_id = 0;
  std::size_t waypoint_index = 0;
  std::uint32_t lap = 0;
  bool done = false;
  std::string writer;
};

/// How the vehicle is flown: the flightplan, or the untrusted-estimate failsafe.
enum class Supervision {
  Flying,   // the mission's active waypoint with its leg's controller
  Holding,  // estimate not trusted: PID holds the position where trust was lost
  Landing,  // not trusted for land_after_s: level, open-loop descent at land_rate_mps; never undone
  GeofenceHold,  // the stop point reached the geofence: braked to rest and held there until a new flightplan
};

/// Why a step gave no command (or that it gave one).
enum class StepResult {
  Command,         // out, controller and supervision are set
  Stale,           // the estimate is older than state_timeout_s: no command
  Repeated,        // this estimate (writer, seq) was acted on already
  InvalidState,    // non-finite position or velocity, or not a unit quaternion: dropped
  WaitingForPlan,  // no mission yet (none received, or waiting for a peer's progress)
};

/// What happened in a step, for the node's log and drop counters.
struct StepEvents {
  bool started_plan = false;          // a flightplan started (mission() is the new one)
  bool resumed_from_peer = false;     // ... at the waypoint a peer reported
  bool peer_out_of_plan = false;      // ... and the peer's progress did not fit the plan
  std::string peer_writer;            // the peer that was resumed from or refused
  bool waypoint_changed = false;      // the active waypoint advanced
  bool hold_started = false;          // trust was lost: holding at hold_p_W()
  bool landing_started = false;       // held for land_after_s: landing
  bool trust_returned = false;        // trust came back before the landing: resuming
  bool geofence_hold_started = false; // the stop point reached the fence: braking to hold at hold_p_W()
  double held_s = 0.0;                // s held, with landing_started and trust_returned
};

struct Step {
  StepResult result = StepResult::WaitingForPlan;
  GuidanceOutput out;                 // the setpoint (with the landing override) and the controller's status
  std::string_view controller;        // the controller that ran
  Supervision supervision = Supervision::Flying;
  StepEvents events;
};

/// The supervision of one guidance: owns the mission and the three controller variants.
class Supervisor {
 public:
  /// params must be valid (swiftlet::params::check); a flightplan is offered with offer_plan.
  explicit Supervisor(const SupervisorParams& params);

  /// A flightplan to fly from the next step on, checked against limits() (flightplan_check.hpp):
  /// ok() when taken, else the rule it breaks; a refused plan changes nothing (the current one
  /// is flown on). The plan being flown, offered again (a transient-local resend), changes nothing.
  PlanCheck offer_plan(Flightplan plan);

  /// What flightplans are checked against: the geofence, the ground, the vehicle's reachable speed.
  const PlanLimits& limits() const { return limits_; }

  /// Whether a peer's progress is still wanted (a flightplan waits to start); once false it stays so.
  bool listening() const { return listening_; }

  /// One estimate at now_ns (ns, the loop's time): the supervision decisions and, with
  /// StepResult::Command, the controller's output. peer is the newest progress of another
  /// guidance heard, if any.
  Step step(std::int64_t now_ns, const SupervisedEstimate& estimate, const std::optional<PeerProgress>& peer);

  const std::optional<Mission>& mission() const { return mission_; }
  Supervision supervision() const {
    return landing_ ? Supervision::Landing
           : holding_ ? Supervision::Holding
           : fence_hold_ ? Supervision::GeofenceHold
                         : Supervision::Flying;
  }
  const Eigen::Vector3d& hold_p_W() const { return hold_p_W_; }
  /// N, the landing's collective thrust: weight less the drag at land_rate_mps (W - Cd v).
  double landing_thrust_n() const;

 private:
  bool is_new(const SupervisedEstimate& e);
  void start_mission(const Eigen::Vector3d& p_WB, StepEvents& events);
  void reset_controllers();
  Controller& controller_for(const Waypoint& w);
  /// The untrusted-estimate failsafe: starts the hold (and the landing when due), aims target
  /// at the hold, and returns the controller that flies it.
  Controller& hold(const Eigen::Vector3d& p_WB, double yaw_rad, double t_s, Target& target, StepEvents& events);
  /// The in-flight geofence: starts the hold when the stop point reaches the fence; while it
  /// lasts, aims target at the hold and returns bang-bang, which brakes to it at the tilt limit.
  Controller* hold_inside_fence(const GuidanceState& gs, const Eigen::Quaterniond& q_WB, Target& target,
                                StepEvents& events);

  SupervisorParams p_;
  PlanLimits limits_;
  std::map<std::string, std::unique_ptr<Controller>, std::less<>> controllers_;
  std::optional<Flightplan> pending_;
  std::optional<Mission> mission_;
  bool listening_;
  std::optional<PeerProgress> peer_;
  std::int64_t first_estimate_ns_ = -1;  // ns, first estimate with a flightplan waiting for its start
  std::string last_writer_;
  std::uint64_t last_seq_ = 0;
  bool have_state_ = false;
  bool holding_ = false;
  bool landing_ = false;
  bool fence_hold_ = false;              // until the next flightplan starts
  double hold_since_s_ = 0.0;
  double hold_yaw_rad_ = 0.0;
  Eigen::Vector3d hold_p_W_ = Eigen::Vector3d::Zero();
};

}  // namespace swiftlet::guidance
