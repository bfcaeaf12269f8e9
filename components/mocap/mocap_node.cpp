// The mocap process: feeds every sim/truth sample to the Optitrack-like source and, when each
// sample's delivery time (latency + jitter) has come, publishes it on mocap/pose (output: dds)
// or sends it as a NatNet frame over UDP as a Motive server does (output: natnet), answering
// connect requests on its command port; the NatNet ingest (components/natnet/) takes it from
// there.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/time.hpp"
#include "components/mocap/mocap_node_params.hpp"
#include "components/mocap/mocap_source.hpp"
#include "components/mocap/motive_frame.hpp"
#include "components/mocap/pose_msg.hpp"
#include "components/natnet/natnet_udp.hpp"
#include "components/natnet/natnet_writer.hpp"

#include <spdlog/fmt/fmt.h>

#include <memory>

namespace swiftlet::mocap {
namespace {

// Input name for Health's drop counts of the mock server's command port (not a DDS topic).
constexpr const char* kCommandInput = "natnet/command";
constexpr int kMaxCommandsPerRun = 64;

// The mock Motive server's sockets: frames out to the destination, connects answered.
class MotiveServer {
 public:
  explicit MotiveServer(const natnet::NatNetServerParams& p) {
    natnet::parse_version(p.version, version_);
    destination_ = *natnet::endpoint(p.destination, p.data_port);
    const natnet::Endpoint local = *natnet::endpoint(p.local_address, p.command_port);
    command_ = std::make_unique<natnet::UdpSocket>(local, false);
    data_ = std::make_unique<natnet::UdpSocket>(natnet::Endpoint{local.address, 0}, false);
    if (natnet::is_multicast_ipv4(p.destination)) data_->set_multicast_send(p.multicast_ttl, local.address);
    info_.server.name = "swiftlet mock Motive";
    info_.server.app_version = {3, 1, 0, 0};
    info_.server.natnet = version_;
    info_.clock_hz = kMotiveClockHz;
    info_.data_port = static_cast<std::uint16_t>(p.data_port);
    info_.multicast = natnet::is_multicast_ipv4(p.destination);
    natnet::parse_ipv4(p.destination, info_.multicast_group.data());
  }

  /// Answers every waiting connect with the server info; counts what else came.
  void serve(DropCounter& drops, const std::shared_ptr<spdlog::logger>& log) {
    natnet::Endpoint from;
    for (int i = 0; i < kMaxCommandsPerRun && command_->receive(buf_, from); ++i) {
      const int id = natnet::message_id(buf_.data(), buf_.size());
      if (id == natnet::kConnect) {
        natnet::ConnectRequest c;
        const natnet::ParseResult r = natnet::parse_connect(buf_.data(), buf_.size(), c);
        if (r != natnet::ParseResult::Ok) {
          drops.add(kCommandInput, natnet::to_string(r));
          continue;
        }
        command_->send_to(from, natnet::write_server_info(info_));
        if (clients_ == 0) log->info("natnet: '{}' at {} connected", c.client.name, natnet::to_string(from));
        ++clients_;
      } else if (id != natnet::kKeepAlive) {
        drops.add(kCommandInput, "unexpected-message");
      }
    }
  }

  /// Sends the frame of sample s; false when the kernel refused it. Its transmit ticks are read
  /// off the system clock at the send itself, as Motive's are, so that an ingest sharing the
  /// clock (natnet.server_clock: system) measures the hop alone. Real time only (see set-up).
  bool send(const PoseSample& s) {
    if (epoch_ns_ < 0) epoch_ns_ = s.stamp_ns;
    const natnet::Frame frame = motive_frame(s, epoch_ns_, system_ns());
    return data_->send_to(destination_, natnet::write_frame(frame, version_));
  }

  const natnet::Endpoint& destination() const { return destination_; }
  natnet::Endpoint command() const { return command_->local(); }

 private:
  natnet::Version version_;
  natnet::Endpoint destination_;
  natnet::ServerInfo info_;
  std::unique_ptr<natnet::UdpSocket> command_;
  std::unique_ptr<natnet::UdpSocket> data_;
  std::vector<std::uint8_t> buf_;
  std::int64_t epoch_ns_ = -1;
  std::uint64_t clients_ = 0;
};

class MocapNode {
 public:
  MocapNode(ComponentContext& ctx, const MocapNodeParams& p) : ctx_(ctx), p_(p), source_(p.mocap) {
    truth_sub_ = ctx.node.subscriber(topics::kTruth, 256);
    if (p.output == "natnet") {
      if (ctx.node.gated()) {
        throw params::ParamError(
            "key 'output': value 'natnet' runs in real time only: a UDP hop has no lockstep barrier; allowed in "
            "lockstep: dds (docs/natnet.md, Lockstep)");
      }
      server_ = std::make_unique<MotiveServer>(p.natnet);
      ctx.log->info("mocap: mock Motive server, NatNet {} frames to {}, command port {}", p.natnet.version,
                    natnet::to_string(server_->destination()), natnet::to_string(server_->command()));
    } else {
      pose_pub_ = ctx.node.publisher(topics::kMocapPose);
    }
    ctx.executor.add_periodic("mocap", p.loop_rate_hz, [this](std::int64_t t) { tick(t); });
    ctx.log->info("mocap at {} Hz, noise {} m / {} rad, latency {} s + [0, {}] s, dropout {}, outages '{}' ({})",
                  p.mocap.rate_hz, p.mocap.position_noise_m, p.mocap.heading_noise_rad, p.mocap.latency_s,
                  p.mocap.jitter_s, p.mocap.dropout_probability, p.mocap.outages, p.mocap.outage_mode);
  }

  /// Runtime parameter changes (ParamService): the source model changes from the next sample on.
  std::string set_params(const MocapNodeParams& p) {
    if (p.loop_rate_hz != p_.loop_rate_hz) return "loop_rate_hz applies at start-up only";
    if (p.output != p_.output) return "output applies at start-up only";
    if (!(p.natnet == p_.natnet)) return "the natnet group applies at start-up only";
    p_ = p;
    source_.set_params(p.mocap);
    ctx_.log->info("mocap now at {} Hz, latency {} s + [0, {}] s, dropout {}", p.mocap.rate_hz, p.mocap.latency_s,
                   p.mocap.jitter_s, p.mocap.dropout_probability);
    return {};
  }

 private:
  void take_truth() {
    truth_sub_->drain([&](const msg::GroundTruth& g) {
      if (!all_finite(g.p_WB()) || !is_unit_quaternion(g.q_WB())) {
        ctx_.node.drops().add(topics::kTruth, "nan");
        return;
      }
      const auto stamp = static_cast<std::int64_t>(g.stamp_ns());
      if (have_truth_ && stamp <= last_truth_ns_) {
        ctx_.node.drops().add(topics::kTruth, "stale");
        return;
      }
      have_truth_ = true;
      last_truth_ns_ = stamp;
      source_.add_truth(TruthPose{stamp, to_eigen(g.p_WB()), to_quat(g.q_WB()).normalized()});
    });
  }

  void count_losses() {
    const MocapStats& s = source_.stats();
    if (s.dropout > counted_.dropout) ctx_.node.drops().add(topics::kMocapPose, to_string(LossReason::Dropout), s.dropout - counted_.dropout);
    if (s.outage > counted_.outage) ctx_.node.drops().add(topics::kMocapPose, to_string(LossReason::Outage), s.outage - counted_.outage);
    counted_ = s;
  }

  void tick(std::int64_t now_ns) {
    take_truth();
    if (server_) server_->serve(ctx_.node.drops(), ctx_.log);
    for (const PoseSample& s : source_.release(now_ns)) {
      ++window_published_;
      if (!s.tracked) ++window_untracked_;
      if (server_) {
        if (!server_->send(s)) ctx_.node.drops().add(topics::kMocapPose, "send-failed");
        continue;
      }
      msg::MocapPose m = pose_msg(s);
      pose_pub_->publish(m);
    }
    count_losses();
    report(now_ns);
  }

  // Health: the achieved rate over about one second, and whether the body is tracked.
  void report(std::int64_t now_ns) {
    if (window_start_ns_ < 0) window_start_ns_ = now_ns;
    const double window_s = ns_to_s(now_ns - window_start_ns_);
    if (window_s < 1.0) return;
    const double rate_hz = double(window_published_) / window_s;
    const std::uint64_t untracked = window_untracked_;
    window_published_ = 0;
    window_untracked_ = 0;
    window_start_ns_ = now_ns;
    const char* verb = server_ ? "sending NatNet frames at" : "publishing";
    if (!have_truth_) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for sim/truth");
    } else if (untracked > 0) {
      ctx_.health.set(msg::HEALTH_DEGRADED, fmt::format("{} {:.1f} Hz, {} samples untracked in the last {:.1f} s", verb,
                                                        rate_hz, untracked, window_s));
    } else if (rate_hz < 0.5 * p_.mocap.rate_hz) {
      ctx_.health.set(msg::HEALTH_DEGRADED, fmt::format("{} {:.1f} Hz of {:.1f} Hz (losses: {} dropout, {} outage)", verb,
                                                        rate_hz, p_.mocap.rate_hz, source_.stats().dropout,
                                                        source_.stats().outage + source_.stats().untracked));
    } else {
      ctx_.health.set(msg::HEALTH_OK, fmt::format("{} {:.1f} Hz of {:.1f} Hz", verb, rate_hz, p_.mocap.rate_hz));
    }
  }

  ComponentContext& ctx_;
  MocapNodeParams p_;
  MocapSource source_;
  MocapStats counted_;
  bool have_truth_ = false;
  std::int64_t last_truth_ns_ = 0;
  std::int64_t window_start_ns_ = -1;
  std::uint64_t window_published_ = 0;
  std::uint64_t window_untracked_ = 0;
  std::unique_ptr<Subscriber<msg::GroundTruth>> truth_sub_;
  std::unique_ptr<Publisher<msg::MocapPose>> pose_pub_;
  std::unique_ptr<MotiveServer> server_;
};

}  // namespace
}  // namespace swiftlet::mocap

namespace swiftlet {

int mocap_main(int argc, char** argv, Hosted* hosted) {
  return component_main<mocap::MocapNode, mocap::MocapNodeParams>(argc, argv, hosted, "mocap",
                                                                  "swiftlet Optitrack-like mocap source");
}

}  // namespace swiftlet
