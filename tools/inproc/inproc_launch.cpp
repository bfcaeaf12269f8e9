#include "tools/inproc/inproc_launch.hpp"

#include "common/params.hpp"
#include "common/time.hpp"
#include "tools/inproc/inproc_config.hpp"
#include "tools/inproc/inproc_flight.hpp"
#include "tools/inproc/inproc_recorder.hpp"
#include "tools/launch/flight_end.hpp"
#include "tools/launch/run_directory.hpp"
#include "tools/report/metrics.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace swiftlet::inproc {
namespace {

using Clock = std::chrono::steady_clock;

// s of CPU time this thread has used: on a shared machine the wall time of the stepping says how
// much CPU the run was given as much as what the flight costs.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The launcher's loop (tools/launch/launcher.cpp) on the flight's ticks: 50 Hz, at the first tick
// at or after each due time, as a lockstep loop runs.
class InprocLauncher {
 public:
  InprocLauncher(const launch::RunPlan& plan, bool quiet, InprocFlight& flight)
      : plan_(plan), quiet_(quiet), flight_(flight), faults_(plan.scenario.faults) {}

  /// Steps the flight until the run ends; returns the summary of the run.
  launch::RunSummary fly();

 private:
  void tick();
  void apply_faults(double t);
  bool check_end(double t);
  void end(const std::string& outcome, const std::string& detail);
  void event(const std::string& kind, const std::string& detail);
  void print_progress(double t);

  const launch::RunPlan& plan_;
  const bool quiet_;
  InprocFlight& flight_;
  std::vector<launch::Fault> faults_;  // not yet applied
  std::string outcome_, outcome_detail_;
  std::vector<recorder::Recording::Event> events_;
  std::int64_t t_start_ns_ = -1;
  std::int64_t done_at_ns_ = -1;
  double last_t_s_ = 0.0;
  double first_step_cpu_s_ = 0.0, last_step_cpu_s_ = 0.0;
  Clock::time_point wall_start_ = Clock::now(), first_step_wall_, last_step_wall_, last_progress_;
};

void InprocLauncher::event(const std::string& kind, const std::string& detail) {
  const std::int64_t t = t_start_ns_ < 0 ? 0 : flight_.now_ns() - t_start_ns_;
  events_.push_back({t, kind, detail});
  if (!quiet_) std::cerr << "\rlaunch: " << kind << ": " << detail << "\033[K\n";
}

void InprocLauncher::end(const std::string& outcome, const std::string& detail) {
  if (!outcome_.empty()) return;
  outcome_ = outcome;
  outcome_detail_ = detail;
  event("end", outcome + (detail.empty() ? "" : ": " + detail));
}

void InprocLauncher::apply_faults(double t) {
  for (auto it = faults_.begin(); it != faults_.end();) {
    if (t < it->at_s) {
      ++it;
      continue;
    }
    // check_inproc let set faults on the mocap through only.
    event("fault", "set " + it->component + "." + it->assignment);
    try {
      flight_.set_mocap(it->assignment);
    } catch (const params::ParamError& e) {
      event("fault", std::string("refused by the mocap: ") + e.what());
    }
    it = faults_.erase(it);
  }
}

void InprocLauncher::tick() {
  const auto wall_now = Clock::now();
  if (t_start_ns_ < 0) {
    t_start_ns_ = flight_.now_ns();
    first_step_wall_ = wall_now;
    first_step_cpu_s_ = thread_cpu_s();
    if (const std::string err = flight_.offer_flightplan(plan_.flightplan); !err.empty()) {
      event("flightplan", "refused by guidance: " + err);
    }
    event("flightplan", plan_.scenario.flightplan + " (" + std::to_string(plan_.flightplan.waypoints.size()) +
                            " waypoints, " + std::to_string(plan_.flightplan.laps) + " laps)");
  }
  const double t = static_cast<double>(flight_.now_ns() - t_start_ns_) * 1e-9;
  last_step_wall_ = wall_now;
  last_step_cpu_s_ = thread_cpu_s();
  last_t_s_ = t;
  apply_faults(t);
  if (check_end(t)) return;
  print_progress(t);
}

bool InprocLauncher::check_end(double t) {
  const auto& status = flight_.status();
  if (status && status->plan_id() == plan_.flightplan.id && status->flightplan_done() && done_at_ns_ < 0) {
    done_at_ns_ = flight_.now_ns();
    event("flightplan-done", "after " + std::to_string(t) + " s");
  }
  const double done_for_s = done_at_ns_ < 0 ? -1.0 : ns_to_s(flight_.now_ns() - done_at_ns_);
  const auto e = launch::flight_end(plan_.scenario, &flight_.truth(), t, done_for_s);
  if (e) end(e->outcome, e->detail);
  return e.has_value();
}

void InprocLauncher::print_progress(double t) {
  const auto wall = Clock::now();
  if (quiet_ || wall - last_progress_ <= std::chrono::milliseconds(500)) return;
  last_progress_ = wall;
  const auto& status = flight_.status();
  const double wall_s = std::chrono::duration<double>(wall - wall_start_).count();
  char line[200];
  std::snprintf(line, sizeof line, "\rlaunch: t %6.2f s  %5.0fx real time  waypoint %u/%zu  lap %u/%u  %s\033[K", t,
                wall_s > 0 ? t / wall_s : 1.0, status ? status->waypoint_index() + 1 : 0,
                plan_.flightplan.waypoints.size(), status ? status->lap() + 1 : 0, plan_.flightplan.laps,
                status ? status->reason().c_str() : "waiting for guidance");
  std::cerr << line << std::flush;
}

launch::RunSummary InprocLauncher::fly() {
  const std::int64_t period_ns = 20'000'000;  // the launcher's 50 Hz loop
  std::int64_t next_ns = -1;
  while (outcome_.empty()) {
    flight_.step();
    const std::int64_t now = flight_.now_ns();
    if (next_ns < 0) next_ns = now;
    if (now < next_ns) continue;
    tick();
    next_ns += period_ns;
    if (next_ns <= now) next_ns += ((now - next_ns) / period_ns + 1) * period_ns;
  }
  if (!quiet_) {
    const double wall_s = std::chrono::duration<double>(last_step_wall_ - first_step_wall_).count();
    const double cpu_s = last_step_cpu_s_ - first_step_cpu_s_;
    char line[200];
    std::snprintf(line, sizeof line, "\nlaunch: stepping %.2f s of flight in %.3f s wall (%.0fx), %.3f s CPU of the "
                  "flight's thread (%.0fx, %.2f us per tick)\n", last_t_s_, wall_s, wall_s > 0 ? last_t_s_ / wall_s : 0.0,
                  cpu_s, cpu_s > 0 ? last_t_s_ / cpu_s : 0.0, cpu_s / (last_t_s_ * 1e9 / double(flight_.period_ns())) * 1e6);
    std::cerr << line;
  }
  launch::RunSummary s;
  s.outcome = outcome_;
  s.outcome_detail = outcome_detail_;
  s.stepping_wall_s = std::chrono::duration<double>(last_step_wall_ - first_step_wall_).count();
  s.stepping_sim_s = last_t_s_;
  s.events = events_;
  return s;
}

std::vector<std::string> component_names(const InprocComponents& c) {
  return {c.plant_name, c.mocap_name, c.estimator_name, c.guidance_name, c.attitude_name};
}

}  // namespace

int run_inproc(const launch::RunPlan& plan, const launch::LaunchOptions& options) {
  const auto wall_start = Clock::now();
  check_inproc(plan);
  const InprocComponents components = inproc_components(plan);
  launch::prepare_run_directory(plan);
  if (!options.quiet) {
    std::cerr << "launch: " << plan.scenario.name << " (in process, no DDS, " << plan.scenario.controller << ", seed "
              << plan.scenario.seed << ") -> " << report::display_path(plan.out_dir) << "\n";
  }
  launch::RunSummary summary;
  {
    InprocRecorder recorder(plan.out_dir + "/recording.sqlite", component_names(components));
    InprocFlight flight(components, plan.vehicle, recorder);
    InprocLauncher launcher(plan, options.quiet, flight);
    summary = launcher.fly();
    recorder.finish();
  }
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return launch::finish_run_directory(plan, summary, options.quiet, options.report);
}

}  // namespace swiftlet::inproc
