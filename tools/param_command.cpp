#include "tools/param_command.hpp"

#include "common/dds_node.hpp"
#include "common/params.hpp"
#include "common/time.hpp"
#include "tools/keystore_option.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <thread>

namespace swiftlet::tools {

std::optional<msg::ParamReply> ask(int domain, const std::string& target, msg::ParamOp op, const std::string& key,
                                   const std::string& value, double timeout_s, const Credentials& credentials) {
  // In a secured run Fast DDS 2.9 now and then never completes this participant's handshake with
  // the target (docs/security.md); a new participant handshakes anew. Responders answer a
  // repeated request_id without acting again, so the request keeps its id across participants.
  // A secured handshake takes 1-3 s on the 2-core VM, longer under load: renewing sooner would
  // cut off one that was still going.
  auto renew_after = std::chrono::seconds(5);
  struct Client {
    Node node;
    std::unique_ptr<Publisher<msg::ParamRequest>> requests;
    std::unique_ptr<Subscriber<msg::ParamReply>> replies;
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
    Client(int domain, const Credentials& credentials)
        : node(NodeOptions{"param-" + std::to_string(getpid()), domain, "", -1, true, credentials}),
          requests(node.publisher(topics::kParamRequest)),
          replies(node.subscriber(topics::kParamReply, 64)) {}
  };
  auto client = std::make_unique<Client>(domain, credentials);
  msg::ParamRequest r;
  r.request_id((static_cast<std::uint64_t>(getpid()) << 32) ^ static_cast<std::uint64_t>(monotonic_ns()));
  r.target(target);
  r.op(op);
  r.key(key);
  r.value(value);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto next_send = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    const auto now = std::chrono::steady_clock::now();
    if (credentials.secured() && now - client->started >= renew_after) {
      const auto peers = client->node.peers();
      if (std::find(peers.begin(), peers.end(), target) == peers.end()) {
        client.reset();  // one participant of this process at a time
        client = std::make_unique<Client>(domain, credentials);
        next_send = std::chrono::steady_clock::now();
        renew_after *= 2;
      }
    }
    // Resent until answered: discovery may not have matched the responder's reader when the
    // first copy went out.
    if (std::chrono::steady_clock::now() >= next_send && client->requests->matched_subscribers() > 0) {
      r.stamp_ns(static_cast<std::uint64_t>(system_ns()));
      client->requests->publish(r);
      next_send = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    }
    std::optional<msg::ParamReply> answer;
    client->replies->drain([&](const msg::ParamReply& a) {
      if (a.request_id() == r.request_id() && a.responder().to_string() == target) answer = a;
    });
    if (answer) return answer;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

namespace {

struct ParamOptions {
  std::string target;  // COMPONENT.KEY
  std::string value;
  bool set = false;
  int domain = -1;
  double timeout_s = 5.0;
  ToolIdentity identity;
};

int run_param(const ParamOptions& o) {
  const auto dot = o.target.find('.');
  const std::string component = o.target.substr(0, dot);
  const std::string key = dot == std::string::npos ? "" : o.target.substr(dot + 1);
  if (component.empty() || (o.set && key.empty())) {
    std::cerr << "param: '" << o.target << "' is not COMPONENT.KEY (e.g. mocap.mocap.rate_hz)\n";
    return params::kParamErrorExitCode;
  }
  const int domain = o.domain >= 0 ? o.domain : domain_from_env(0);
  const auto answer = ask(domain, component, o.set ? msg::PARAM_SET : msg::PARAM_GET, key, o.value, o.timeout_s,
                          o.identity.credentials());
  if (!answer) {
    std::cerr << "param: no answer from component '" << component << "' on DDS domain " << domain << " within "
              << o.timeout_s << " s\n";
    return 1;
  }
  if (!answer->ok()) {
    std::cerr << "param: " << answer->message().to_string() << "\n";
    return params::kParamErrorExitCode;
  }
  std::cout << o.target << ": " << answer->value().to_string() << "\n";
  return 0;
}

}  // namespace

void add_param_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("param", "get or set a parameter of a running component");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ParamOptions>();
  auto* get = cmd->add_subcommand("get", "print a parameter (COMPONENT alone: all of them)");
  get->add_option("target", o->target, "COMPONENT.KEY, e.g. mocap.mocap.rate_hz")->required();
  auto* set = cmd->add_subcommand("set", "validate and apply a new value, as at start-up");
  set->add_option("target", o->target, "COMPONENT.KEY")->required();
  set->add_option("value", o->value, "the value, in YAML")->required();
  for (auto* c : {get, set}) {
    c->add_option("--domain", o->domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
    c->add_option("--timeout", o->timeout_s, "s to wait for the answer")->check(CLI::Range(0.1, 600.0));
    add_keystore_option(c, o->identity);
  }
  get->callback([o] { throw CLI::RuntimeError(run_as_identity("param", [&] { return run_param(*o); })); });
  set->callback([o] {
    o->set = true;
    throw CLI::RuntimeError(run_as_identity("param", [&] { return run_param(*o); }));
  });
}

}  // namespace swiftlet::tools
