#pragma once
// The `swiftlet mission send` verb: what a ground station does. It checks a flightplan file with
// the rules guidance flies by (components/guidance/flightplan_check.hpp), publishes it on
// mission/flightplan as the launcher does, and waits for guidance to say whether it took it.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet mission send FILE [--scenario S] [--domain N] [--guidance NAME] [--timeout S]`.
/// Exit codes: 0 guidance flies the plan; 2 refused (by the check here or by guidance: the rule
/// and the waypoint are printed) or a bad option or file; 1 no guidance answered in time.
void add_mission_command(CLI::App& app);

}  // namespace swiftlet::tools
