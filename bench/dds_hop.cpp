// One DDS hop between two processes on one host: a StateEstimate published at 512 Hz with the
// swiftlet "sensor" profile, stamped (CLOCK_REALTIME) just before write(); the receiver stamps
// arrival in its on_sample callback (the Fast DDS listener thread, where swiftlet components see
// samples) and the difference is the one-way latency.
//
//   dds_hop [--samples N] [--warmup W] [--rate HZ] [--domain D] [--label L] [--out FILE]
//
// The process re-executes itself (/proc/self/exe) with "--role recv" as the receiver. The QoS
// file is the one swiftlet uses (SWIFTLET_QOS_FILE when set, which both processes inherit).
// Prints (and writes to --out) one JSON object: received/lost counts and latency percentiles.

#include "common/dds_node.hpp"
#include "common/messages.hpp"
#include "common/process.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace swiftlet;
using Clock = std::chrono::steady_clock;

constexpr const char* kTopic = "bench/dds_hop";

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Args {
  std::string role = "send";
  int samples = 2000;
  int warmup = 100;
  double rate_hz = 512.0;
  int domain = 80;
  std::string label = "default";
  std::string out;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "dds_hop: " << k << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--role") a.role = next();
    else if (k == "--samples") a.samples = std::stoi(next());
    else if (k == "--warmup") a.warmup = std::stoi(next());
    else if (k == "--rate") a.rate_hz = std::stod(next());
    else if (k == "--domain") a.domain = std::stoi(next());
    else if (k == "--label") a.label = next();
    else if (k == "--out") a.out = next();
    else {
      std::cerr << "dds_hop: unknown argument " << k << "\n";
      std::exit(2);
    }
  }
  if (a.samples < 10 || a.warmup < 0 || a.rate_hz <= 0.0 || a.domain < 0 || a.domain > 232) {
    std::cerr << "dds_hop: bad arguments\n";
    std::exit(2);
  }
  return a;
}

// Receiver: keeps the latency of samples seq >= warmup until it has `samples` of them, then writes
// one latency (ns) per line to --out, the first line being "<received> <first_seq> <last_seq>".
int receive(const Args& a) {
  Node node(NodeOptions{"dds_hop_recv", a.domain, default_qos_file()});
  std::vector<std::int64_t> lat(std::size_t(a.samples), 0);
  std::atomic<int> n{0};
  std::uint64_t first_seq = 0, last_seq = 0;
  std::mutex m;
  std::condition_variable cv;
  auto sub = node.subscriber<msg::StateEstimate>(kTopic, "sensor", 0);
  sub->on_sample([&](const msg::StateEstimate& s) {
    const std::int64_t now = realtime_ns();
    if (s.seq() < std::uint64_t(a.warmup)) return;
    const int i = n.load(std::memory_order_relaxed);
    if (i >= a.samples) return;
    if (i == 0) first_seq = s.seq();
    last_seq = s.seq();
    lat[std::size_t(i)] = now - std::int64_t(s.stamp_ns());
    n.store(i + 1, std::memory_order_release);
    if (i + 1 == a.samples) {
      std::lock_guard lock(m);
      cv.notify_all();
    }
  });
  const auto timeout = std::chrono::duration<double>(double(a.samples + a.warmup) / a.rate_hz * 2.0 + 20.0);
  {
    std::unique_lock lock(m);
    cv.wait_for(lock, timeout, [&] { return n.load(std::memory_order_acquire) >= a.samples; });
  }
  sub->on_sample(nullptr);
  const int got = n.load(std::memory_order_acquire);
  std::ofstream f(a.out);
  f << got << " " << first_seq << " " << last_seq << "\n";
  for (int i = 0; i < got; ++i) f << lat[std::size_t(i)] << "\n";
  return got == a.samples ? 0 : 3;
}

double pct(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const double idx = p * double(sorted.size() - 1);
  const auto lo = std::size_t(std::floor(idx));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (idx - double(lo));
}

int send(const Args& a) {
  const std::string tmp = "/tmp/dds_hop." + std::to_string(getpid()) + ".lat";
  Node node(NodeOptions{"dds_hop_send", a.domain, default_qos_file()});
  auto pub = node.publisher<msg::StateEstimate>(kTopic, "sensor");
  ChildProcess child({"/proc/self/exe", "--role", "recv", "--samples", std::to_string(a.samples), "--warmup",
                      std::to_string(a.warmup), "--rate", std::to_string(a.rate_hz), "--domain",
                      std::to_string(a.domain), "--out", tmp},
                     {}, "");
  const auto t_start = Clock::now();
  while (pub->matched_subscribers() < 1) {
    if (Clock::now() - t_start > std::chrono::seconds(15)) {
      std::cerr << "dds_hop: the receiver was not discovered within 15 s\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the reader side match too

  msg::StateEstimate s;
  for (int k = 0; k < 3; ++k) {
    s.p_WB()[std::size_t(k)] = 0.1 * k;
    s.v_WB_W()[std::size_t(k)] = 1.0 + k;
    s.a_WB_W()[std::size_t(k)] = -0.5 * k;
    s.w_WB_B()[std::size_t(k)] = 0.01 * k;
  }
  s.q_WB() = {1.0, 0.0, 0.0, 0.0};
  s.position_trusted(true);
  s.mocap_age_s(0.004);

  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / a.rate_hz));
  const long max_sends = long(double(a.samples + a.warmup) * 1.5) + long(a.rate_hz * 5.0);
  auto next = Clock::now();
  long sent = 0;
  std::optional<ExitStatus> st;
  for (; sent < max_sends; ++sent) {
    next += period;
    std::this_thread::sleep_until(next);
    const std::int64_t now = realtime_ns();
    s.stamp_ns(std::uint64_t(now));
    s.origin_ns(std::uint64_t(now));
    pub->publish(s);
    if ((sent & 63) == 0 && (st = child.poll())) break;
  }
  while (!st) {
    if (Clock::now() - next > std::chrono::seconds(5)) {
      child.terminate();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    st = child.poll();
  }

  std::ifstream f(tmp);
  long got = 0;
  std::uint64_t first_seq = 0, last_seq = 0;
  f >> got >> first_seq >> last_seq;
  std::vector<double> us;
  us.reserve(std::size_t(std::max(0L, got)));
  for (long i = 0; i < got; ++i) {
    std::int64_t v = 0;
    if (!(f >> v)) break;
    us.push_back(double(v) * 1e-3);
  }
  std::remove(tmp.c_str());
  std::sort(us.begin(), us.end());
  double mean = 0.0;
  for (double v : us) mean += v;
  if (!us.empty()) mean /= double(us.size());
  const long span = us.empty() ? 0 : long(last_seq - first_seq + 1);
  nlohmann::json j = {{"label", a.label},
                      {"qos_file", default_qos_file()},
                      {"rate_hz", a.rate_hz},
                      {"samples", long(us.size())},
                      {"lost", std::max(0L, span - long(us.size()))},
                      {"mean_us", mean},
                      {"p50_us", pct(us, 0.50)},
                      {"p99_us", pct(us, 0.99)},
                      {"max_us", us.empty() ? NAN : us.back()},
                      {"min_us", us.empty() ? NAN : us.front()}};
  const std::string text = j.dump();
  std::cout << text << std::endl;
  if (!a.out.empty()) std::ofstream(a.out) << text << "\n";
  return long(us.size()) == a.samples ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    return a.role == "recv" ? receive(a) : send(a);
  } catch (const std::exception& e) {
    std::cerr << "dds_hop: " << e.what() << "\n";
    return 1;
  }
}
