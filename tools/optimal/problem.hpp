#pragma once
// A minimum-time problem for `swiftlet optimal` and its solution: the waypoints to pass in order,
// what is fixed at the ends, the model level, and the sampled optimal trajectory with the
// solver's verdict. solve() (tools/optimal/solve.cpp) solves it.
// No DDS and no flight: the solver, Eigen and the standard library only.

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/optimal/models.hpp"

namespace swiftlet::optimal {

/// The settings of the transcription and of IPOPT (one params struct, keys in docs/optimal.md).
struct OptimalParams {
  int intervals_per_leg = 40;         // -, trapezoidal intervals between two waypoints (coarse mesh)
  double mesh_tolerance = 0.005;      // -, largest relative change of the optimum from the coarse mesh to
                                      //    the doubled one that counts as converged
  double solver_tolerance = 1e-8;     // -, IPOPT's tol
  int max_iterations = 3000;          // -, IPOPT's max_iter per solve
  double altitude_band_m = 0.0;       // m, the rigid-body model stays this close to the altitudes of its
                                      //    points: the flown guidance holds altitude, and thrust beyond
                                      //    W / (cos theta cos phi) within a band buys horizontal acceleration

  template <class V>
  void visit(V& v) {
    v.number("intervals_per_leg", intervals_per_leg, 4, 400, "-, collocation intervals per leg on the coarse mesh");
    v.number("mesh_tolerance", mesh_tolerance, 1e-5, 0.1,
             "-, largest relative change of the minimum time when the mesh is doubled");
    v.number("solver_tolerance", solver_tolerance, 1e-12, 1e-3, "-, IPOPT convergence tolerance (tol)");
    v.number("max_iterations", max_iterations, 10, 100000, "-, IPOPT iteration limit per solve");
    v.number("altitude_band_m", altitude_band_m, 0.0, 100.0,
             "m, rigid-body model: largest distance above or below the altitudes of the points");
  }
};

/// One point the trajectory passes, in order. Radius 0: exactly through p_W.
struct PassPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, NED
  double acceptance_radius_m = 0.0;               // m, >= 0
};

struct Problem {
  ModelLevel level = ModelLevel::PointMass;
  std::vector<PassPoint> points;                 // >= 2: start, ..., end
  std::optional<Eigen::Vector3d> v_start_W;      // m/s, NED; empty: free
  std::optional<Eigen::Vector3d> v_end_W;        // m/s, NED; empty: free
  bool periodic = false;                         // the end state equals the start state (a lap)
  double heading_rad = 0.0;                      // rad, yaw held throughout
  double max_tilt_deg = 0.0;                     // deg, the flight's tilt limit (the guidance's vehicle.max_tilt_deg),
                                                 //   at most the vehicle's; 0: the vehicle's
};

enum class Status {
  Optimal,           // both meshes converged and agree within mesh_tolerance
  Infeasible,        // IPOPT found the constraints infeasible: the problem is out of the vehicle's reach
  NotConverged,      // IPOPT stopped at its iteration limit or could not make progress
  MeshNotConverged,  // each mesh solved, but doubling it moved the optimum beyond mesh_tolerance
  SolverFailed,      // IPOPT reported an error (numerical trouble, invalid numbers)
  InvalidProblem,    // contradictory or unreachable by construction; see message
};
std::string_view to_string(Status s);
/// Exit code of `swiftlet optimal` for a status (docs/optimal.md, Exit codes).
int exit_code(Status s);

/// One knot of the trajectory.
struct Sample {
  double t_s = 0.0;       // s from the start
  Eigen::VectorXd x;      // the model's states (names from the model)
  Eigen::VectorXd u;      // the model's inputs
};

struct Solution {
  Status status = Status::InvalidProblem;
  std::string message;                 // why, for every status but Optimal
  double time_s = 0.0;                 // s, minimum time on the fine mesh (meaningful when Optimal)
  double coarse_time_s = 0.0;          // s, the same on the coarse mesh
  std::vector<double> leg_times_s;     // s, time between consecutive points, fine mesh
  std::vector<Eigen::Vector3d> pass_velocity_W;  // m/s, velocity at each point, fine mesh
  std::vector<Sample> samples;         // fine mesh knots
  int iterations = 0;                  // -, IPOPT iterations of both solves
  std::string solver_status;           // IPOPT's return status of the last solve
  std::vector<const char*> state_names;
  std::vector<const char*> input_names;

  /// Relative change of the minimum time from the coarse to the fine mesh.
  double mesh_change() const { return time_s > 0.0 ? std::abs(time_s - coarse_time_s) / time_s : 0.0; }
  /// First time (s) the forward tilt changes sign from accelerating to braking, NaN if never.
  double first_switch_s = std::numeric_limits<double>::quiet_NaN();
};

/// "" when the problem is well posed for the vehicle, else what is wrong (contradictory or
/// unreachable by construction: a speed beyond the model's terminal speed, a radius < 0, ...).
std::string validate(const Problem& p, const vehicle::VehicleParams& v);

/// Solves on the coarse mesh and on the doubled mesh; the result is the fine one's.
Solution solve(const Problem& p, const vehicle::VehicleParams& v, const OptimalParams& s = {});

}  // namespace swiftlet::optimal
