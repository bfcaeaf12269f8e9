#pragma once
// Runtime parameters over DDS: every component answers param/request for its instance name.
// A get returns the current value; a set is validated exactly as at start-up (same checks, same
// message) and then handed to the component's `std::string set_params(const P&)`, which applies
// it or says why it cannot ("" when applied). A component without set_params refuses every set.
// Requests are handled on the executor, between loop runs, so no loop sees a half-applied change.
// It changes no value itself: the component's set_params decides.

#include "common/component_context.hpp"
#include "common/params.hpp"
#include "common/time.hpp"

#include <string>

namespace swiftlet {

template <class C, class P>
concept ChangesParamsAtRuntime = requires(C& c, const P& p) {
  { c.set_params(p) } -> std::convertible_to<std::string>;
};

template <class P, class Component>
class ParamService {
 public:
  ParamService(ComponentContext& ctx, P& params, Component& component)
      : ctx_(ctx), params_(params), component_(component) {
    requests_ = ctx.node.subscriber(topics::kParamRequest, 64);
    replies_ = ctx.node.publisher(topics::kParamReply);
    ctx.executor.add_periodic("params", 20.0, [this](std::int64_t t) { serve(t); });
  }

 private:
  void serve(std::int64_t now_ns) {
    requests_->drain([&](const msg::ParamRequest& r) {
      if (r.target().to_string() != ctx_.node.name()) return;
      msg::ParamReply reply;
      reply.stamp_ns(static_cast<std::uint64_t>(now_ns));
      reply.request_id(r.request_id());
      reply.responder(ctx_.node.name().substr(0, 31));
      reply.key(r.key());
      const std::string key = r.key().to_string();
      std::string error;
      try {
        if (r.op() == msg::PARAM_SET) error = set(key, r.value().to_string());
      } catch (const params::ParamError& e) {
        error = e.what();
      }
      const YAML::Node current = params::detail::find(params::dump(params_), key);
      if (error.empty() && !key.empty() && !current.IsDefined()) {
        std::vector<std::string> keys;
        params::detail::leaf_keys(params::dump(params_), "", keys);
        error = "unknown key '" + key + "'; known keys: " + params::detail::join(keys, ", ");
      }
      YAML::Emitter e;
      e << YAML::Flow << (key.empty() ? params::dump(params_) : current);
      reply.ok(error.empty());
      reply.value(error.empty() ? std::string(e.c_str()).substr(0, 1023) : std::string());
      reply.message(error.substr(0, 511));
      replies_->publish(reply);
    });
  }

  std::string set(const std::string& key, const std::string& value) {
    P candidate = params_;
    params::apply_assignment(candidate, key + "=" + value, "param set");  // throws as at start-up
    if constexpr (ChangesParamsAtRuntime<Component, P>) {
      const std::string refused = component_.set_params(candidate);
      if (!refused.empty()) return ctx_.node.name() + ": " + refused;
      params_ = candidate;
      ctx_.log->info("param set {} = {}", key, value);
      return {};
    } else {
      return ctx_.node.name() + " applies its parameters at start-up only; restart it with --set " + key + "=" + value;
    }
  }

  ComponentContext& ctx_;
  P& params_;
  Component& component_;
  std::unique_ptr<Subscriber<msg::ParamRequest>> requests_;
  std::unique_ptr<Publisher<msg::ParamReply>> replies_;
};

}  // namespace swiftlet
