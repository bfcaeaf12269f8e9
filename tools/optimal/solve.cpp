// The mesh sequence of a minimum-time solve: the coarse mesh from straight lines, the doubled
// mesh from the coarse optimum, and the verdict on both (tools/optimal/problem.hpp).
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <cmath>
#include <sstream>

#include "tools/optimal/collocation.hpp"
#include "tools/optimal/problem.hpp"

namespace swiftlet::optimal {
namespace {

// The horizontal acceleration (m/s^2) the tilt and thrust limits allow while holding altitude:
// the top speed of both models is this over Cd / m.
double level_accel_limit_mps2(const vehicle::VehicleParams& v) {
  const double tilt = std::min(v.max_tilt_rad(), v.max_level_tilt_rad());
  return v.gravity_mps2 * std::tan(tilt);
}

Status status_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return Status::Optimal;
    case Ipopt::Infeasible_Problem_Detected:
      return Status::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Restoration_Failed:
    case Ipopt::Feasible_Point_Found:
      return Status::NotConverged;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
      return Status::InvalidProblem;
    default:
      return Status::SolverFailed;
  }
}

const char* ipopt_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Internal_Error";
  }
}

struct MeshResult {
  Ipopt::ApplicationReturnStatus ipopt = Ipopt::Internal_Error;
  std::vector<double> z;
  int iterations = 0;
};

// warm: the start is a converged optimum at half the resolution. Its bang-bang inputs sit on
// their bounds, and IPOPT's default barrier start (mu 0.1, bounds pushed 1 % inward) throws that
// away and can end in another local optimum; a small mu keeps it.
template <class Model>
MeshResult solve_mesh(const Model& model, const Problem& p, int intervals, std::vector<double> start,
                      const OptimalParams& s, bool warm) {
  Ipopt::SmartPtr<CollocationNlp<Model>> nlp = new CollocationNlp<Model>(model, p, intervals, s.altitude_band_m, std::move(start));
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", s.solver_tolerance);
  app->Options()->SetIntegerValue("max_iter", s.max_iterations);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (warm) {
    app->Options()->SetNumericValue("mu_init", 1e-5);
    app->Options()->SetNumericValue("bound_push", 1e-6);
    app->Options()->SetNumericValue("bound_frac", 1e-6);
  }
  MeshResult r;
  r.ipopt = app->Initialize();
  if (r.ipopt != Ipopt::Solve_Succeeded) return r;
  r.ipopt = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  r.z = nlp->result();
  if (Ipopt::IsValid(app->Statistics())) r.iterations = app->Statistics()->IterationCount();
  return r;
}

// The doubled mesh's start: the coarse knots at even indices, their midpoints between.
template <class Model>
std::vector<double> refine(const std::vector<double>& coarse, int coarse_knots, int legs) {
  constexpr int NK = Model::kStates + Model::kInputs;
  const int fine_knots = 2 * (coarse_knots - 1) + 1;
  std::vector<double> z(static_cast<std::size_t>(fine_knots * NK + legs));
  for (int k = 0; k < fine_knots; ++k) {
    const int a = k / 2, b = (k + 1) / 2;
    for (int i = 0; i < NK; ++i) {
      z[static_cast<std::size_t>(k * NK + i)] =
          0.5 * (coarse[static_cast<std::size_t>(a * NK + i)] + coarse[static_cast<std::size_t>(b * NK + i)]);
    }
  }
  for (int j = 0; j < legs; ++j) {
    z[static_cast<std::size_t>(fine_knots * NK + j)] = coarse[static_cast<std::size_t>(coarse_knots * NK + j)];
  }
  return z;
}

template <class Model>
double total_time(const std::vector<double>& z, int legs) {
  double t = 0.0;
  for (int j = 0; j < legs; ++j) t += z[z.size() - static_cast<std::size_t>(legs - j)];
  return t;
}

template <class Model>
void fill_trajectory(const Model& model, const std::vector<double>& z, int intervals, int legs, Solution& out) {
  constexpr int NX = Model::kStates, NU = Model::kInputs, NK = NX + NU;
  const int knots = legs * intervals + 1;
  out.leg_times_s.clear();
  for (int j = 0; j < legs; ++j) out.leg_times_s.push_back(z[static_cast<std::size_t>(knots * NK + j)]);
  out.samples.clear();
  double t = 0.0;
  for (int k = 0; k < knots; ++k) {
    if (k > 0) t += out.leg_times_s[static_cast<std::size_t>((k - 1) / intervals)] / intervals;
    Sample smp;
    smp.t_s = t;
    smp.x = Eigen::Map<const Eigen::VectorXd>(&z[static_cast<std::size_t>(k * NK)], NX);
    smp.u = Eigen::Map<const Eigen::VectorXd>(&z[static_cast<std::size_t>(k * NK + NX)], NU);
    out.samples.push_back(smp);
  }
  out.pass_velocity_W.clear();
  for (int j = 0; j <= legs; ++j) {
    const Sample& smp = out.samples[static_cast<std::size_t>(j * intervals)];
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int d = 0; d < Model::kPosDims; ++d) v(d) = smp.x(Model::kVelIndex + d);
    out.pass_velocity_W.push_back(v);
  }
  for (std::size_t k = 1; k < out.samples.size(); ++k) {
    const Sample& a = out.samples[k - 1];
    const Sample& b = out.samples[k];
    const double ta = model.forward_tilt(a.x.data(), a.u.data());
    const double tb = model.forward_tilt(b.x.data(), b.u.data());
    if (ta > 0.0 && tb <= 0.0) {
      out.first_switch_s = a.t_s + (b.t_s - a.t_s) * ta / (ta - tb);
      break;
    }
  }
  for (const char* n : Model::state_names()) out.state_names.push_back(n);
  for (const char* n : Model::input_names()) out.input_names.push_back(n);
}

template <class Model>
Solution solve_with(const Model& model, const Problem& p, const vehicle::VehicleParams& v, const OptimalParams& s) {
  Solution out;
  const int legs = static_cast<int>(p.points.size()) - 1;
  const int n = s.intervals_per_leg;
  const double accel_guess = 0.5 * level_accel_limit_mps2(v);
  const MeshResult coarse =
      solve_mesh(model, p, n, CollocationNlp<Model>::initial_guess(model, p, n, accel_guess), s, false);
  out.iterations = coarse.iterations;
  out.solver_status = ipopt_name(coarse.ipopt);
  out.status = status_of(coarse.ipopt);
  if (out.status != Status::Optimal) {
    out.message = std::string("coarse mesh (") + std::to_string(n) + " intervals per leg): IPOPT " + out.solver_status;
    if (!coarse.z.empty()) fill_trajectory(model, coarse.z, n, legs, out);
    return out;
  }
  out.coarse_time_s = total_time<Model>(coarse.z, legs);
  const MeshResult fine = solve_mesh(model, p, 2 * n, refine<Model>(coarse.z, legs * n + 1, legs), s, true);
  out.iterations += fine.iterations;
  out.solver_status = ipopt_name(fine.ipopt);
  out.status = status_of(fine.ipopt);
  if (!fine.z.empty()) fill_trajectory(model, fine.z, 2 * n, legs, out);
  if (out.status != Status::Optimal) {
    out.message = std::string("fine mesh (") + std::to_string(2 * n) + " intervals per leg): IPOPT " + out.solver_status;
    return out;
  }
  out.time_s = total_time<Model>(fine.z, legs);
  if (out.mesh_change() > s.mesh_tolerance) {
    std::ostringstream m;
    m << "doubling the mesh to " << 2 * n << " intervals per leg moved the minimum time from " << out.coarse_time_s
      << " s to " << out.time_s << " s (" << 100.0 * out.mesh_change() << " %, tolerance " << 100.0 * s.mesh_tolerance
      << " %): raise intervals_per_leg";
    out.status = Status::MeshNotConverged;
    out.message = m.str();
  }
  return out;
}

}  // namespace

std::string_view to_string(Status s) {
  switch (s) {
    case Status::Optimal: return "optimal";
    case Status::Infeasible: return "infeasible";
    case Status::NotConverged: return "not_converged";
    case Status::MeshNotConverged: return "mesh_not_converged";
    case Status::SolverFailed: return "solver_failed";
    case Status::InvalidProblem: return "invalid_problem";
  }
  return "unknown";
}

int exit_code(Status s) {
  switch (s) {
    case Status::Optimal: return 0;
    case Status::InvalidProblem: return 2;
    case Status::Infeasible: return 3;
    case Status::NotConverged: return 4;
    case Status::MeshNotConverged: return 5;
    case Status::SolverFailed: return 6;
  }
  return 6;
}

namespace {
// The vehicle as this flight may use it: the problem's tilt limit in place of the vehicle's.
vehicle::VehicleParams flown_vehicle(const Problem& p, const vehicle::VehicleParams& v) {
  vehicle::VehicleParams f = v;
  if (p.max_tilt_deg > 0.0) f.max_tilt_deg = p.max_tilt_deg;
  return f;
}
}  // namespace

std::string validate(const Problem& p, const vehicle::VehicleParams& vehicle_file) {
  if (std::string e = vehicle_file.validate(); !e.empty()) return "vehicle: " + e;
  if (!std::isfinite(p.max_tilt_deg) || p.max_tilt_deg < 0.0 || p.max_tilt_deg > vehicle_file.max_tilt_deg) {
    std::ostringstream m;
    m << "max_tilt_deg " << p.max_tilt_deg << " deg: allowed 0 (the vehicle's) or up to the vehicle's "
      << vehicle_file.max_tilt_deg << " deg";
    return m.str();
  }
  const vehicle::VehicleParams v = flown_vehicle(p, vehicle_file);
  if (p.points.size() < 2) return "a problem needs at least two points (start and end)";
  if (!std::isfinite(p.heading_rad)) return "heading must be finite";
  const bool point_mass = p.level == ModelLevel::PointMass;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const PassPoint& q = p.points[i];
    const std::string name = "point " + std::to_string(i);
    if (!q.p_W.allFinite()) return name + ": position must be finite";
    if (!std::isfinite(q.acceptance_radius_m) || q.acceptance_radius_m < 0.0) return name + ": acceptance radius must be >= 0 m";
    if (!point_mass && q.p_W.z() > 0.0) return name + ": below the ground (p_W z > 0 in NED)";
    if (i > 0) {
      const Eigen::Vector3d d = q.p_W - p.points[i - 1].p_W;
      const double len = point_mass ? d.head<2>().norm() : d.norm();
      if (len < 1e-6) return name + ": zero-length leg from point " + std::to_string(i - 1);
    }
  }
  if (p.periodic) {
    if (p.points.size() < 3) return "a lap needs at least two legs";
    if (p.v_start_W || p.v_end_W) return "a lap has free speeds: its end state is its start state";
    if ((p.points.front().p_W - p.points.back().p_W).norm() > 1e-9) return "a lap must end where it starts";
  }
  const double top_speed = level_accel_limit_mps2(v) * v.mass_kg / v.drag_coefficient_kgps;
  for (const auto* vel : {&p.v_start_W, &p.v_end_W}) {
    if (!*vel) continue;
    const char* which = vel == &p.v_start_W ? "entry" : "exit";
    if (!(*vel)->allFinite()) return std::string(which) + " velocity must be finite";
    if (point_mass && (*vel)->z() != 0.0) return std::string(which) + " velocity: the point-mass model holds altitude (v z must be 0)";
    if ((*vel)->norm() >= top_speed) {
      std::ostringstream m;
      m << "unreachable: " << which << " speed " << (*vel)->norm() << " m/s is at or above the top speed " << top_speed
        << " m/s that the tilt and thrust limits sustain against drag";
      return m.str();
    }
  }
  return {};
}

Solution solve(const Problem& p, const vehicle::VehicleParams& vehicle_file, const OptimalParams& s) {
  const vehicle::VehicleParams v = flown_vehicle(p, vehicle_file);
  if (std::string e = validate(p, vehicle_file); !e.empty()) {
    Solution out;
    out.status = Status::InvalidProblem;
    out.message = e;
    return out;
  }
  if (p.level == ModelLevel::PointMass) {
    return solve_with(PointMassModel::of(guidance::VehicleParams::of(v), p.heading_rad), p, v, s);
  }
  return solve_with(RigidBodyModel::of(v, p.heading_rad), p, v, s);
}

}  // namespace swiftlet::optimal
