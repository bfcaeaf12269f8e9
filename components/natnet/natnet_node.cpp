// The NatNet ingest process: receives Motive's frames over UDP (a multicast group or unicast),
// learns the server's NatNet version by the connect handshake on its command port, and
// publishes the configured rigid body's pose on mocap/pose in NED. Sockets are polled without
// blocking from the node's loop, so the executor never waits on the network.

#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/time.hpp"
#include "components/entries.hpp"
#include "components/natnet/natnet_ingest.hpp"
#include "components/natnet/natnet_node_params.hpp"
#include "components/natnet/natnet_udp.hpp"
#include "components/natnet/natnet_writer.hpp"

#include <spdlog/fmt/fmt.h>

#include <memory>

namespace swiftlet::natnet {
namespace {

// Input names for Health's drop counts: the NatNet stream is not a DDS topic.
constexpr const char* kDataInput = "natnet/data";
constexpr const char* kCommandInput = "natnet/command";
// Datagrams read per socket and loop run: at 1000 Hz that is 256000 a second, far above any
// Motive rate, while a flood cannot hold the loop; what the kernel drops beyond its buffer is
// counted as "overflow".
constexpr int kMaxDatagramsPerRun = 256;
constexpr int kReceiveBufferBytes = 1 << 20;

Endpoint must(const std::optional<Endpoint>& e, const char* key) {
  if (!e) throw params::ParamError(std::string("key '") + key + "' is not an IPv4 address");
  return *e;
}

class NatNetNode {
 public:
  NatNetNode(ComponentContext& ctx, const NatNetNodeParams& p) : ctx_(ctx), p_(p), ingest_(p.natnet) {
    if (ctx.node.gated()) {
      throw params::ParamError(
          "the NatNet ingest runs in real time only: a UDP hop has no lockstep barrier, so lockstep runs take "
          "mocap/pose from the mocap directly (docs/natnet.md, Lockstep)");
    }
    const NatNetParams& n = p.natnet;
    server_ = must(endpoint(n.server_address, n.command_port), "server_address");
    const Endpoint local = must(endpoint(n.local_address, 0), "local_address");
    const bool multicast = n.connection == "multicast";
    // A multicast receiver binds the port on every address and shares it (other NatNet clients
    // on this host listen to the same group); a unicast one owns its address and port.
    const Endpoint data_bind{multicast ? 0u : local.address, static_cast<std::uint16_t>(n.data_port)};
    data_ = std::make_unique<UdpSocket>(data_bind, multicast);
    data_->set_receive_buffer(kReceiveBufferBytes);
    if (multicast) {
      data_->join_multicast(must(endpoint(n.multicast_group, 0), "multicast_group").address, local.address);
    }
    command_ = std::make_unique<UdpSocket>(local, false);
    pose_pub_ = ctx.node.publisher(topics::kMocapPose);
    ctx.executor.add_periodic("natnet", p.loop_rate_hz, [this](std::int64_t t) { tick(t); });
    ctx.log->info("natnet: {} on {} port {}, server {} (command port), rigid body {}, version {}", n.connection,
                  multicast ? n.multicast_group : n.local_address, n.data_port, to_string(server_), n.rigid_body_id,
                  n.version);
  }

 private:
  void tick(std::int64_t now_ns) {
    const std::int64_t mono_ns = monotonic_ns();
    handshake(mono_ns);
    // In unicast, Motive may send frames to the socket that connected, or to the data port.
    drain(*command_, kCommandInput, counted_overflow_command_);
    drain(*data_, kDataInput, counted_overflow_data_);
    report(now_ns);
  }

  void handshake(std::int64_t mono_ns) {
    const NatNetParams& n = p_.natnet;
    if (!ingest_.server()) {
      if (last_connect_ns_ < 0 || mono_ns - last_connect_ns_ >= s_to_ns(n.connect_retry_s)) {
        ConnectRequest c;
        c.client.name = "swiftlet";
        c.client.natnet = ingest_.version().value_or(Version{4, 1, 0, 0});
        command_->send_to(server_, write_connect(c));
        last_connect_ns_ = mono_ns;
      }
    } else if (n.connection == "unicast" && (last_keep_alive_ns_ < 0 || mono_ns - last_keep_alive_ns_ >= s_to_ns(n.keep_alive_s))) {
      command_->send_to(server_, write_keep_alive());
      last_keep_alive_ns_ = mono_ns;
    }
  }

  // counted: the socket's kernel drops already added to Health.
  void drain(UdpSocket& socket, const char* input, std::uint32_t& counted) {
    Endpoint from;
    for (int i = 0; i < kMaxDatagramsPerRun && socket.receive(buf_, from); ++i) {
      const bool had_server = ingest_.server().has_value();
      const IngestResult r = ingest_.on_datagram(buf_, system_ns());
      if (!r.drop.empty()) {
        ctx_.node.drops().add(input, r.drop);
        ++window_dropped_;
      } else if (r.pose) {
        publish(*r.pose);
      } else if (!had_server && ingest_.server()) {
        const ServerInfo& s = *ingest_.server();
        ctx_.log->info("natnet: server '{}' {}.{}.{}.{} speaks NatNet {} (clock {} Hz); parsing frames as {}", s.server.name,
                       s.server.app_version[0], s.server.app_version[1], s.server.app_version[2],
                       s.server.app_version[3], to_string(s.server.natnet), s.clock_hz,
                       to_string(ingest_.version().value_or(Version{})));
      }
    }
    if (socket.kernel_drops() != counted) {
      ctx_.node.drops().add(input, "overflow", std::uint32_t(socket.kernel_drops() - counted));
      counted = socket.kernel_drops();
    }
  }

  void publish(const IngestPose& pose) {
    msg::MocapPose m;
    m.stamp_ns(static_cast<std::uint64_t>(pose.stamp_ns));
    m.origin_ns(static_cast<std::uint64_t>(pose.stamp_ns));
    m.rigid_body_id(pose.rigid_body_id);
    m.p_WB(to_array(pose.p_WB));
    m.q_WB(to_array(pose.q_WB));
    m.tracked(true);
    m.sent_ns(static_cast<std::uint64_t>(pose.sent_ns));
    pose_pub_->publish(m);
    ++window_published_;
    last_pose_ns_ = pose.receive_ns;
  }

  // Health: the rate of poses published over about one second, and what stands in the way.
  void report(std::int64_t now_ns) {
    if (window_start_ns_ < 0) window_start_ns_ = now_ns;
    const double window_s = ns_to_s(now_ns - window_start_ns_);
    if (window_s < 1.0) return;
    const double rate_hz = double(window_published_) / window_s;
    const std::uint64_t dropped = window_dropped_;
    window_published_ = 0;
    window_dropped_ = 0;
    window_start_ns_ = now_ns;
    if (!ingest_.version()) {
      ctx_.health.set(msg::HEALTH_STARTING, fmt::format("waiting for the server info of {}", to_string(server_)));
    } else if (last_pose_ns_ < 0) {
      ctx_.health.set(msg::HEALTH_STARTING, fmt::format("no pose of rigid body {} yet ({} datagrams dropped)",
                                                        p_.natnet.rigid_body_id, dropped));
    } else if (rate_hz == 0.0) {
      ctx_.health.set(msg::HEALTH_DEGRADED, fmt::format("no pose of rigid body {} in the last {:.1f} s ({} dropped)",
                                                        p_.natnet.rigid_body_id, window_s, dropped));
    } else {
      ctx_.health.set(msg::HEALTH_OK, fmt::format("publishing {:.1f} Hz of rigid body {} (NatNet {}, {} dropped)",
                                                  rate_hz, p_.natnet.rigid_body_id,
                                                  to_string(ingest_.version().value_or(Version{})), dropped));
    }
  }

  ComponentContext& ctx_;
  NatNetNodeParams p_;
  NatNetIngest ingest_;
  Endpoint server_;
  std::unique_ptr<UdpSocket> data_;
  std::unique_ptr<UdpSocket> command_;
  std::unique_ptr<Publisher<msg::MocapPose>> pose_pub_;
  std::vector<std::uint8_t> buf_;
  std::int64_t last_connect_ns_ = -1;
  std::int64_t last_keep_alive_ns_ = -1;
  std::int64_t last_pose_ns_ = -1;
  std::int64_t window_start_ns_ = -1;
  std::uint64_t window_published_ = 0;
  std::uint64_t window_dropped_ = 0;
  std::uint32_t counted_overflow_data_ = 0;
  std::uint32_t counted_overflow_command_ = 0;
};

}  // namespace
}  // namespace swiftlet::natnet

namespace swiftlet {

int natnet_main(int argc, char** argv, Hosted* hosted) {
  return component_main<natnet::NatNetNode, natnet::NatNetNodeParams>(argc, argv, hosted, "natnet",
                                                                      "swiftlet NatNet (Optitrack Motive) ingest");
}

}  // namespace swiftlet
