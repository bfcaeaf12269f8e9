#pragma once
// The seeded fuzz loop over the NatNet parsers, shared by the GoogleTest case (NatNetFuzz.*) and
// the sanitized executable (natnet_fuzz_sanitized, ctest natnet.fuzz_asan_ubsan): random
// datagrams, and golden and written packets mutated (bit flips, bytes, boundary integers, cuts,
// insertions). A parse must never read out of bounds (the sanitizers see it) and an Ok frame
// must write back to the very bytes it came from. The ingest takes every case too, so that its
// conversions and sample clock see whatever a frame can hold.

#include "components/natnet/natnet_ingest.hpp"
#include "components/natnet/natnet_packet.hpp"
#include "components/natnet/natnet_writer.hpp"
#include "tests/natnet/golden_bytes.hpp"

#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace swiftlet::natnet::fuzz {

struct Totals {
  std::uint64_t cases = 0;
  std::uint64_t ok = 0;
  std::uint64_t refused = 0;
  std::uint64_t rewrite_mismatch = 0;  // Ok frames that did not write back identically (must be 0)
  std::uint64_t poses = 0;             // cases the ingest turned into a pose
  std::uint64_t bad_poses = 0;         // poses with a non-finite or non-unit value (must be 0)
};

/// SWIFTLET_RANDOM_COUNT, else fallback.
inline std::uint64_t case_count(std::uint64_t fallback) {
  const char* s = std::getenv("SWIFTLET_RANDOM_COUNT");
  if (s == nullptr || *s == '\0') return fallback;
  const unsigned long long n = std::strtoull(s, nullptr, 10);
  return n > 0 ? n : fallback;
}

inline std::vector<std::vector<std::uint8_t>> seeds() {
  std::vector<std::vector<std::uint8_t>> out{golden::frame_packet(false).b, golden::frame_packet(true).b};
  Frame f;
  f.frame_number = 3;
  RigidBody b;
  b.id = 1;
  b.params = kTrackingValid;
  f.rigid_bodies = {b, b};
  Asset a;
  a.id = 4;
  a.rigid_bodies = {b};
  a.markers.resize(2);
  f.assets = {a};
  for (const Version v : {Version{3, 0}, Version{3, 1}, Version{4, 0}, Version{4, 1}}) out.push_back(write_frame(f, v));
  ServerInfo info;
  info.server.name = "Motive";
  info.server.natnet = Version{4, 1};
  out.push_back(write_server_info(info));
  ConnectRequest c;
  out.push_back(write_connect(c));
  return out;
}

inline void mutate(std::vector<std::uint8_t>& p, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : std::size_t(rng() % n); };
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    switch (rng() % 6) {
      case 0:  // flip a bit
        if (!p.empty()) p[pick(p.size())] ^= std::uint8_t(1u << (rng() % 8));
        break;
      case 1:  // a random byte
        if (!p.empty()) p[pick(p.size())] = std::uint8_t(rng());
        break;
      case 2: {  // a boundary integer (counts and byte counts live in i32/u32 fields)
        static const std::uint32_t kEdges[] = {0u, 1u, 2u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 0xfffeu, 300u, 65535u};
        if (p.size() >= 4) {
          const std::size_t at = pick(p.size() - 3);
          const std::uint32_t v = kEdges[rng() % (sizeof kEdges / sizeof kEdges[0])];
          for (int i = 0; i < 4; ++i) p[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
        }
        break;
      }
      case 3:  // cut
        p.resize(pick(p.size() + 1));
        break;
      case 4: {  // insert bytes
        const std::size_t at = pick(p.size() + 1);
        const std::size_t n = 1 + pick(8);
        std::vector<std::uint8_t> extra(n);
        for (auto& x : extra) x = std::uint8_t(rng());
        p.insert(p.begin() + std::ptrdiff_t(at), extra.begin(), extra.end());
        break;
      }
      default:  // keep the header consistent with the new length, so that the body is parsed
        if (p.size() >= 4) {
          const std::size_t n = std::min<std::size_t>(p.size() - 4, 65535);
          p[2] = std::uint8_t(n & 0xff);
          p[3] = std::uint8_t(n >> 8);
        }
        break;
    }
  }
}

inline Totals run(std::uint64_t cases, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto corpus = seeds();
  const Version versions[] = {Version{3, 0}, Version{3, 1}, Version{4, 0}, Version{4, 1}, Version{2, 9}, Version{5, 0}};
  Totals t;
  NatNetParams ingest_params;
  ingest_params.rigid_body_id = 1;
  NatNetIngest ingest(ingest_params);
  {
    ServerInfo s;
    s.server.natnet = Version{4, 1};
    s.clock_hz = 1000000;
    const auto b = write_server_info(s);
    ingest.on_datagram(b, 0);
  }
  Frame frame;
  ServerInfo info;
  ConnectRequest connect;
  std::vector<std::uint8_t> p;
  for (std::uint64_t i = 0; i < cases; ++i) {
    if (rng() % 4 == 0) {
      // Random bytes behind a plausible header half of the time.
      p.resize(std::size_t(rng() % 600));
      for (auto& x : p) x = std::uint8_t(rng());
      if (p.size() >= 4 && rng() % 2 == 0) {
        p[0] = std::uint8_t(rng() % 2 ? kFrameOfData : kServerInfo);
        p[1] = 0;
        p[2] = std::uint8_t((p.size() - 4) & 0xff);
        p[3] = std::uint8_t((p.size() - 4) >> 8);
      }
    } else {
      p = corpus[rng() % corpus.size()];
      mutate(p, rng);
    }
    const Version v = versions[rng() % (sizeof versions / sizeof versions[0])];
    ParseOptions options;
    options.rigid_bodies_only = rng() % 4 == 0;
    const ParseResult r = parse_frame(p.data(), p.size(), v, frame, options);
    if (r == ParseResult::Ok) {
      ++t.ok;
      if (!options.rigid_bodies_only && write_frame(frame, v) != p) ++t.rewrite_mismatch;
    } else {
      ++t.refused;
    }
    (void)parse_server_info(p.data(), p.size(), info);
    (void)parse_connect(p.data(), p.size(), connect);
    const IngestResult in = ingest.on_datagram(p, std::int64_t(i) * 1000000);
    if (in.pose) {
      ++t.poses;
      if (!in.pose->p_WB.allFinite() || std::abs(in.pose->q_WB.norm() - 1.0) > 1e-9) ++t.bad_poses;
    }
    ++t.cases;
  }
  return t;
}

}  // namespace swiftlet::natnet::fuzz
