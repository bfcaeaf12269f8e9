#include "tools/inproc/inproc_config.hpp"

#include "common/params.hpp"
#include "components/guidance/guidance_setup.hpp"

#include <map>

namespace swiftlet::inproc {
namespace {

using params::ParamError;

// The processes' own options that decide nothing in process: their parameters come from
// --params and --set only.
void load_from_argv(auto& p, const launch::PlannedComponent& c) {
  std::string file;
  std::vector<std::string> sets;
  const auto& a = c.argv;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] == "--params") file = a[i + 1];
    if (a[i] == "--set") sets.push_back(a[i + 1]);
  }
  try {
    params::load(p, file, sets);
  } catch (const ParamError& e) {
    throw ParamError("component '" + c.spec.name + "': " + e.what());
  }
}

void check_rate(const std::string& scenario, const std::string& component, const char* key, double rate_hz,
                double plant_hz, bool at_least) {
  const bool ok = at_least ? rate_hz >= plant_hz : rate_hz == plant_hz;
  if (ok) return;
  throw ParamError(scenario + ": component '" + component + "': key '" + key + "' = " + std::to_string(rate_hz) +
                   " Hz: --inproc steps every component once per plant tick (" + std::to_string(plant_hz) +
                   " Hz); allowed: " + (at_least ? "at least" : "exactly") + " the plant's rate_hz, or run without --inproc");
}

void check_faults(const launch::RunPlan& plan) {
  const launch::Scenario& s = plan.scenario;
  for (const auto& f : s.faults) {
    const std::string at = s.path + ": the " + f.kind + " fault at " + std::to_string(f.at_s) + " s";
    if (f.kind == "set") {
      const launch::ComponentSpec* c = s.find(f.component);
      if (!c || c->executable != "mocap") {
        throw ParamError(at + " on '" + f.component + "': in process only the mocap applies parameters in flight "
                         "(as the processes' parameter service); allowed in --inproc: set faults on the mocap");
      }
      continue;
    }
    const std::string why = f.kind == "link_down" ? "takes down the network link between two hosts"
                                                  : "starts or ends a process of the run";
    throw ParamError(at + (f.component.empty() ? "" : " on '" + f.component + "'") + " " + why +
                     ", which --inproc does not have (one thread, no processes, no DDS); allowed in --inproc: set "
                     "faults on the mocap; run this scenario without --inproc");
  }
}

}  // namespace

void check_inproc(const launch::RunPlan& plan) {
  const launch::Scenario& s = plan.scenario;
  if (!plan.lockstep) throw ParamError("--inproc flies on simulated time; drop --realtime");
  if (plan.compose) throw ParamError("--inproc and --compose: choose one (--inproc runs without DDS at all)");
  if (!plan.keystore.empty()) throw ParamError("--inproc and --secure: a secured run secures DDS; --inproc has none");
  if (s.discovery == "server") throw ParamError(s.path + ": discovery: server is DDS discovery; --inproc has no DDS");
  check_faults(plan);  // first: the fault is what a scenario that needs processes is about
  std::map<std::string, std::string> seen;  // executable -> instance name
  for (const auto& c : s.components) {
    if (c.executable == "recorder") continue;  // the in-process run records itself
    if (c.executable == "natnet") {
      throw ParamError(s.path + ": components." + c.name + ": the NatNet ingest reads UDP; --inproc flies the mocap's "
                       "direct path only");
    }
    if (const auto it = seen.find(c.executable); it != seen.end()) {
      throw ParamError(s.path + ": components." + c.name + ": a second " + c.executable + " (beside '" + it->second +
                       "'): a hot standby needs two processes and DDS ownership; --inproc flies one of each");
    }
    if (!c.start) throw ParamError(s.path + ": components." + c.name + ": start: false waits for a start fault; --inproc starts every component at once");
    seen[c.executable] = c.name;
  }
  for (const char* e : {"plant", "mocap", "estimator", "guidance", "attitude"}) {
    if (!seen.count(e)) {
      throw ParamError(s.path + ": components: no " + std::string(e) + "; --inproc flies plant, mocap, estimator, "
                       "guidance and attitude");
    }
  }
}

InprocComponents inproc_components(const launch::RunPlan& plan) {
  InprocComponents out;
  for (const auto& c : plan.components) {
    const std::string& e = c.spec.executable;
    if (e == "plant") {
      load_from_argv(out.plant, c);
      out.plant_name = c.spec.name;
    } else if (e == "mocap") {
      load_from_argv(out.mocap, c);
      out.mocap_name = c.spec.name;
    } else if (e == "estimator") {
      load_from_argv(out.estimator, c);
      out.estimator_name = c.spec.name;
    } else if (e == "attitude") {
      load_from_argv(out.attitude, c);
      out.attitude_name = c.spec.name;
    } else if (e == "guidance") {
      load_from_argv(out.guidance, c);
      out.guidance_name = c.spec.name;
      try {
        out.guidance = guidance::with_vehicle(out.guidance, [](bool, const std::string&) {});
        guidance::check_compensation_available(plan.flightplan, out.guidance);
      } catch (const ParamError& err) {
        throw ParamError("component '" + c.spec.name + "': " + err.what());
      }
    }
  }
  const std::string& sc = plan.scenario.path;
  const double plant_hz = out.plant.rate_hz;
  check_rate(sc, out.guidance_name, "rate_hz", out.guidance.loop.rate_hz, plant_hz, false);
  check_rate(sc, out.attitude_name, "rate_hz", out.attitude.loop.rate_hz, plant_hz, false);
  check_rate(sc, out.estimator_name, "loop_rate_hz", out.estimator.loop.rate_hz, plant_hz, true);
  check_rate(sc, out.mocap_name, "loop_rate_hz", out.mocap.loop_rate_hz, plant_hz, true);
  return out;
}

mocap::MocapNodeParams mocap_after_set(const mocap::MocapNodeParams& p, const std::string& assignment) {
  mocap::MocapNodeParams next = p;
  params::apply_assignment(next, assignment, "set fault");
  if (const std::string err = params::check(next); !err.empty()) throw ParamError("set fault " + assignment + ": " + err);
  // The refusals of MocapNode::set_params: what the node reads once when it starts.
  if (next.loop_rate_hz != p.loop_rate_hz) throw ParamError("set fault " + assignment + ": loop_rate_hz applies at start-up only");
  if (next.output != p.output) throw ParamError("set fault " + assignment + ": output applies at start-up only");
  if (!(next.natnet == p.natnet)) throw ParamError("set fault " + assignment + ": the natnet group applies at start-up only");
  return next;
}

}  // namespace swiftlet::inproc
