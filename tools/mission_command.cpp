#include "tools/mission_command.hpp"

#include "common/dds_node.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/time.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/flightplan_msg.hpp"
#include "tools/launch/flightplan_limits.hpp"
#include "tools/keystore_option.hpp"
#include "tools/launch/scenario.hpp"

#include <unistd.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>

namespace swiftlet::tools {
namespace {

struct MissionOptions {
  std::string file;
  std::string scenario;            // the limits of its guidance; empty: a guidance with default parameters
  std::string guidance = "guidance";
  int domain = -1;
  double timeout_s = 10.0;
  ToolIdentity identity;           // --keystore, --enclave: the operator's on a secured domain
};

using Clock = std::chrono::steady_clock;

// The limits guidance checks against: those of the scenario's guidance (its parameter file,
// the arena, its set:, the run's vehicle), else those of a guidance with default parameters.
guidance::PlanLimits limits_for(const MissionOptions& o, int domain, std::string& which) {
  if (o.scenario.empty()) {
    which = "a guidance with default parameters";
    return launch::guidance_plan_limits({});
  }
  const launch::RunPlan run = launch::make_run_plan(launch::load_scenario(resolve_deploy_path(o.scenario)), {}, domain,
                                                    "/tmp/swiftlet-mission-send");
  for (const launch::PlannedComponent& c : run.components) {
    if (c.spec.name == o.guidance) {
      which = "component '" + o.guidance + "' of " + o.scenario;
      return launch::guidance_plan_limits(c.argv);
    }
  }
  throw params::ParamError(o.scenario + ": no component '" + o.guidance + "' (--guidance)");
}

Node open_node(int domain, const Credentials& credentials) {
  return Node(NodeOptions{"mission-" + std::to_string(getpid()), domain, "", -1, true, credentials});
}

// The newest status of the named guidance that arrives before the deadline.
std::optional<msg::GuidanceStatus> status_of(Subscriber<msg::GuidanceStatus>& sub, const std::string& guidance,
                                             Clock::time_point deadline,
                                             const std::function<bool(const msg::GuidanceStatus&)>& wanted) {
  while (Clock::now() < deadline) {
    std::optional<msg::GuidanceStatus> found;
    sub.drain([&](const msg::GuidanceStatus& s) {
      if (s.writer().to_string() == guidance && wanted(s)) found = s;
    });
    if (found) return found;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

int refused(const std::string& who, const std::string& message) {
  std::cerr << "mission send: refused by " << who << ": " << message << "\n";
  return params::kParamErrorExitCode;
}

int send(const MissionOptions& o) {
  const int domain = o.domain >= 0 ? o.domain : domain_from_env(0);
  guidance::Flightplan plan;
  std::string which;
  guidance::PlanLimits limits;
  try {
    plan = guidance::load_flightplan(resolve_deploy_path(o.file));
    limits = limits_for(o, domain, which);
  } catch (const params::ParamError& e) {
    std::cerr << "mission send: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  if (const guidance::PlanCheck c = guidance::check_flightplan(plan, limits); !c.ok()) {
    return refused("the check against " + which, o.file + ": " + c.message);
  }
  Node node = open_node(domain, o.identity.credentials());
  auto statuses = node.subscriber(topics::kGuidanceStatus, 64);
  auto writer = node.publisher(topics::kFlightplan);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout_s));
  const auto before = status_of(*statuses, o.guidance, deadline, [](const msg::GuidanceStatus&) { return true; });
  if (!before) {
    std::cerr << "mission send: no guidance/status from '" << o.guidance << "' on DDS domain " << domain << " within "
              << o.timeout_s << " s\n";
    return 1;
  }
  if (before->plan_id() == plan.id) {
    return refused("this tool", o.file + ": '" + o.guidance + "' flies flightplan " + std::to_string(plan.id) +
                                    " already, and takes a plan with the id it flies as a resend; give this one another id");
  }
  while (writer->matched_subscribers() == 0 && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  msg::Flightplan m = guidance::to_msg(plan);
  m.stamp_ns(static_cast<std::uint64_t>(system_ns()));
  writer->publish(m);
  // Flown, or a refusal counted after the one seen before sending.
  const auto answer = status_of(*statuses, o.guidance, deadline, [&](const msg::GuidanceStatus& st) {
    return st.plan_id() == plan.id || (st.refused_plan_id() == plan.id && st.plans_refused() > before->plans_refused());
  });
  if (!answer) {
    std::cerr << "mission send: '" << o.guidance << "' said nothing of flightplan " << plan.id << " within " << o.timeout_s
              << " s\n";
    return 1;
  }
  if (answer->plan_id() != plan.id) return refused("'" + o.guidance + "'", answer->refusal().to_string());
  std::cout << "mission send: '" << o.guidance << "' flies flightplan " << plan.id << " (" << plan.waypoints.size()
            << " waypoints, " << plan.laps << " laps), waypoint " << answer->waypoint_index() << "\n";
  return 0;
}

}  // namespace

void add_mission_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("mission", "upload a flightplan to a running vehicle");
  cmd->require_subcommand(1);
  auto o = std::make_shared<MissionOptions>();
  auto* s = cmd->add_subcommand("send", "check a flightplan file, publish it on mission/flightplan, wait for guidance");
  s->add_option("file", o->file, "flightplan YAML (deploy/flightplans/ format)")->required();
  s->add_option("--scenario", o->scenario,
                "check against the limits of this scenario's guidance (arena, vehicle, parameters); default: a guidance "
                "with default parameters. Guidance checks again on board with its own");
  s->add_option("--guidance", o->guidance, "instance name of the guidance to wait for");
  s->add_option("--domain", o->domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
  s->add_option("--timeout", o->timeout_s, "s to wait for guidance's answer")->check(CLI::Range(0.1, 600.0));
  add_keystore_option(s, o->identity);
  s->callback([o] { throw CLI::RuntimeError(run_as_identity("mission send", [&] { return send(*o); })); });
}

}  // namespace swiftlet::tools
