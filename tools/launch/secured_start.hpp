#pragma once
// What a secured real-time launch checks before it flies: that every pair of its participants
// has found each other. Debian's Fast DDS 2.9 now and then never completes the DDS-Security
// handshake of one pair, and neither side says so (docs/security.md); each component's Health
// names the participants it has authenticated, and the launcher restarts one side of a lost pair.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet::launch {

/// The launcher's own participant name, as its components see it.
inline constexpr const char* kLauncherParticipant = "launcher";

/// Each started component's peers from its latest Health (Health.peers), or nullopt when its
/// Health has not been seen.
using PeersSeen = std::map<std::string, std::optional<std::vector<std::string>>>;

/// The components to restart, in start order: those not heard from, those that have not found
/// the launcher, and of each pair of components of which one has not found the other, the one
/// started later. started: the components started with the run, in start order. Empty: every
/// pair has found each other.
std::vector<std::string> components_to_restart(const std::vector<std::string>& started, const PeersSeen& peers);

/// The lost pairs in words ("recorder has not found guidance, ..."), for the run's events and an
/// aborted launch's reason; "" when there are none.
std::string describe_lost_pairs(const std::vector<std::string>& started, const PeersSeen& peers);

}  // namespace swiftlet::launch
