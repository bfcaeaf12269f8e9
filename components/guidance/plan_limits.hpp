#pragma once
// The limits a guidance checks flightplans against and flies inside: its geofence and ground
// (GeofenceParams) and the fastest speed its bang-bang model reaches with the vehicle it models.
// Eigen and the standard library only, no DDS.
#include "components/guidance/flightplan_check.hpp"
#include "components/guidance/params.hpp"

#include <Eigen/Core>

namespace swiftlet::guidance {

/// m/s, the fastest desired speed bang-bang flies as asked: max_speed_fraction of the terminal
/// speed g tan(max tilt) m / Cd (bang-bang clamps a faster one, thesis Part I section III).
/// guidance.vehicle must be set (VehicleParams::set_vehicle).
double max_reachable_speed_mps(const GuidanceParams& guidance);

/// The flightplan limits of a guidance with these parameters (speed also at most 30 m/s).
PlanLimits plan_limits(const GuidanceParams& guidance, const GeofenceParams& fence);

/// m, world (NED): where the vehicle comes to rest horizontally if it flies reaction_s on at
/// v_WB_W and then brakes at the tilt limit of the bang-bang model; altitude unchanged.
Eigen::Vector3d stop_point_W(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const GuidanceParams& guidance,
                             double reaction_s);

/// deg, the tilt of the thrust toward the direction of v_WB_W (horizontal): positive while it
/// accelerates the vehicle along its motion, negative while it brakes. thrust_W is the thrust's
/// direction in world (NED), R_WB (0, 0, -1).
double tilt_along_motion_deg(const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& thrust_W);

/// s, flown at the current speed before the brake acts: the fence's reaction_s plus the time to
/// turn the tilt from tilt_along_deg to the full brake (-max tilt) at the vehicle's tilt rate.
double reaction_allowance_s(const GuidanceParams& guidance, const GeofenceParams& fence, double tilt_along_deg);

/// Whether the stop point (after reaction_allowance_s) lies within margin_m of a north or east
/// wall the vehicle moves toward.
bool heading_through_fence(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& thrust_W,
                           const GuidanceParams& guidance, const GeofenceParams& fence);

/// The stop point moved (north and east) into the fence shrunk by margin_m.
Eigen::Vector3d hold_point_inside_W(const Eigen::Vector3d& stop_W, const GeofenceParams& fence);

}  // namespace swiftlet::guidance
