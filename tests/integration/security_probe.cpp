// What an intruder on the domain tries, for tests/integration/secure_flight.sh: a participant (with
// the given enclave, or none) that makes a writer on a command topic with a high ownership
// strength and publishes default samples (rotors stopped, or an invalid setpoint) at 500 Hz.
// Exit codes: 0 the writer was made and a reader matched it (the attack reached its target),
// 1 no reader matched, 2 the writer (or the identity) was refused.
// usage: security_probe DOMAIN TOPIC SECONDS [KEYSTORE ENCLAVE]
#include "common/dds_node.hpp"
#include "common/topics.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace {

template <class T>
int attack(swiftlet::Node& node, const swiftlet::Topic<T>& topic, double seconds) {
  auto pub = node.publisher(topic, 1000);
  int matched = 0;
  // Until a reader matched and had 100 ms of samples (enough to show the attack lands, short
  // enough that the flight survives it), or `seconds` without a match.
  auto end = std::chrono::steady_clock::now() +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  while (std::chrono::steady_clock::now() < end) {
    T sample;
    pub->publish(sample);
    if (matched == 0 && pub->matched_subscribers() > 0) {
      end = std::min(end, std::chrono::steady_clock::now() + std::chrono::milliseconds(100));
    }
    matched = std::max(matched, pub->matched_subscribers());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("security_probe: wrote %llu samples on %s, %d reader(s) matched\n",
              static_cast<unsigned long long>(pub->published()), topic.name, matched);
  return matched > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: security_probe DOMAIN TOPIC SECONDS [KEYSTORE ENCLAVE]\n");
    return 2;
  }
  const std::string topic = argv[2];
  swiftlet::Credentials credentials;
  if (argc == 6) credentials = {argv[4], argv[5]};
  try {
    swiftlet::Node node(swiftlet::NodeOptions{"intruder", std::stoi(argv[1]), "", -1, true, credentials});
    const double seconds = std::stod(argv[3]);
    if (topic == swiftlet::topics::kMotorCommand.name) return attack(node, swiftlet::topics::kMotorCommand, seconds);
    if (topic == swiftlet::topics::kAttitudeSetpoint.name) {
      return attack(node, swiftlet::topics::kAttitudeSetpoint, seconds);
    }
    std::fprintf(stderr, "security_probe: topic '%s'; allowed: %s, %s\n", topic.c_str(),
                 swiftlet::topics::kMotorCommand.name, swiftlet::topics::kAttitudeSetpoint.name);
    return 2;
  } catch (const swiftlet::NotPermitted& e) {
    std::fprintf(stderr, "security_probe: %s\n", e.what());
  } catch (const swiftlet::KeystoreError& e) {
    std::fprintf(stderr, "security_probe: %s\n", e.what());
  }
  return 2;
}
