#include "tools/launch/secured_start.hpp"

#include <algorithm>

namespace swiftlet::launch {

namespace {

bool has_found(const PeersSeen& peers, const std::string& who, const std::string& whom) {
  const auto it = peers.find(who);
  if (it == peers.end() || !it->second) return false;
  return std::find(it->second->begin(), it->second->end(), whom) != it->second->end();
}

bool heard(const PeersSeen& peers, const std::string& who) {
  const auto it = peers.find(who);
  return it != peers.end() && it->second.has_value();
}

}  // namespace

std::vector<std::string> components_to_restart(const std::vector<std::string>& started, const PeersSeen& peers) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < started.size(); ++i) {
    const std::string& c = started[i];
    bool restart = !heard(peers, c) || !has_found(peers, c, kLauncherParticipant);
    for (std::size_t j = 0; j < i && !restart; ++j) {
      // Only a component heard from says whom it has not found; one not heard from is
      // restarted for that already.
      const std::string& earlier = started[j];
      restart = heard(peers, earlier) && (!has_found(peers, c, earlier) || !has_found(peers, earlier, c));
    }
    if (restart) out.push_back(c);
  }
  return out;
}

std::string describe_lost_pairs(const std::vector<std::string>& started, const PeersSeen& peers) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  for (const auto& c : started) {
    if (!heard(peers, c)) {
      add(c + " not heard from");
      continue;
    }
    for (const auto& other : started) {
      if (other != c && heard(peers, other) && !has_found(peers, c, other)) add(c + " has not found " + other);
    }
    if (!has_found(peers, c, kLauncherParticipant)) add(c + " has not found the launcher");
  }
  return out;
}

}  // namespace swiftlet::launch
