#include "tools/topic_command.hpp"

#include "common/dds_node.hpp"
#include "common/signals.hpp"
#include "tools/keystore_option.hpp"
#include "tools/topic/echo_yaml.hpp"
#include "tools/topic/monitor.hpp"
#include "tools/topic/topic_list.hpp"
#include "tools/topic/topic_stats.hpp"
#include "tools/topic/topic_types.hpp"

#include <time.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>

namespace swiftlet::tools {

namespace {

namespace dds = eprosima::fastdds::dds;

// A bad argument: exit code 2, the message names it and what is allowed.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TopicOptions {
  int domain = -1;  // -1: SWIFTLET_DOMAIN, else 0
  std::string qos_file;
  std::string topic;
  double window_s = 1.0;
  int count = 0;  // reports (hz, delay) before exiting; 0: until Ctrl-C
  double wait_s = 1.5;
  bool once = false;
  ToolIdentity identity;
};

int resolve_domain(const TopicOptions& o) {
  if (o.domain >= 0) return o.domain;
  try {
    return domain_from_env(0);
  } catch (const DdsError& e) {
    throw UsageError(e.what());
  }
}

std::string resolve_qos(const TopicOptions& o) { return o.qos_file.empty() ? default_qos_file() : o.qos_file; }

const KnownTopic& require_topic(const std::string& topic) {
  const KnownTopic* t = find_topic(topic);
  if (!t) throw UsageError("unknown topic '" + topic + "'; known topics: " + known_topic_names());
  return *t;
}

// Command topics use exclusive ownership; a shared-ownership reader would not match them.
bool exclusive_ownership(const KnownTopic& t) { return t.profile == "command" || t.profile == "estimate"; }
// State topics (the flightplan) are published on change and kept by their writers for late joiners.
bool late_joiner(const KnownTopic& t) { return t.profile == "state"; }

std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Stamps are CLOCK_REALTIME in real time (docs/architecture.md, Messages).
std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Ctrl-C ends the loops of hz, delay and echo cleanly (exit 0), with DDS torn down in order.
struct StopFlag {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable cv;
  void set() {
    {
      std::lock_guard lock(mutex);
      stop = true;
    }
    cv.notify_all();
  }
  // Sleeps until deadline or a stop; true when stopped.
  bool wait_until(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock lock(mutex);
    return cv.wait_until(lock, deadline, [&] { return stop.load(); });
  }
};

template <class F>
void run_verb(F&& body) {
  int rc = 0;
  try {
    rc = run_as_identity("swiftlet topic", body);
  } catch (const UsageError& e) {
    std::cerr << "swiftlet topic: " << e.what() << "\n";
    rc = 2;
  } catch (const std::exception& e) {
    std::cerr << "swiftlet topic: " << e.what() << "\n";
    rc = 1;
  }
  throw CLI::RuntimeError(rc);
}

// Runs report() once a second until count reports or Ctrl-C.
template <class Report>
int report_loop(StopFlag& stop, int count, Report&& report) {
  auto next = std::chrono::steady_clock::now();
  for (int n = 0; count == 0 || n < count; ++n) {
    next += std::chrono::seconds(1);
    if (stop.wait_until(next)) break;
    const std::string line = report();
    std::fprintf(stdout, "%s\n", line.c_str());
    std::fflush(stdout);
  }
  return 0;
}

WriterKey writer_key(const dds::SampleInfo& info) {
  WriterKey k{};
  const eprosima::fastrtps::rtps::octet* bytes = info.publication_handle.value;
  std::memcpy(k.data(), bytes, k.size());
  return k;
}

// The type of a known topic, as the template argument of f; the table and TopicTypes agree.
template <class F>
int with_topic_type(const KnownTopic& t, F&& f) {
  int rc = 1;
  if (!dispatch_type(t.type, [&](auto tag) { rc = f(tag); })) {
    throw std::logic_error("topic type " + t.type + " is not in TopicTypes");
  }
  return rc;
}

void print_incompatible(const std::string& topic, int incompatible) {
  if (incompatible > 0) {
    std::fprintf(stderr,
                 "swiftlet topic: %d writer(s) on '%s' offer QoS this monitor reader cannot match "
                 "(see `swiftlet topic list`)\n",
                 incompatible, topic.c_str());
  }
}

int run_list(const TopicOptions& o) {
  const int domain = resolve_domain(o);
  std::vector<NamedProfile> profiles;
  const auto endpoints = discover_endpoints(domain, resolve_qos(o), o.wait_s, &profiles, o.identity.credentials());
  const auto rows = summarize_topics(endpoints, profiles);
  if (rows.empty()) {
    std::fprintf(stdout, "no topics discovered on domain %d in %g s\n", domain, o.wait_s);
  } else {
    std::fputs(format_topic_table(rows).c_str(), stdout);
  }
  return 0;
}

// What hz, delay and echo share: the topic (checked), Ctrl-C, a monitoring participant and the
// sample type; watch(topic, participant, stop, tag) does the rest.
template <class Watch>
int watch_topic(const TopicOptions& o, Watch&& watch) {
  const KnownTopic& t = require_topic(o.topic);
  StopFlag stop;
  ShutdownSignals signals([&](int) { stop.set(); });
  MonitorParticipant participant(resolve_domain(o), resolve_qos(o), nullptr, o.identity.credentials());
  return with_topic_type(t, [&](auto tag) { return watch(t, participant, stop, tag); });
}

// hz and delay: the listener adds to windowed stats under `mutex`; once a second format(report,
// matched writers) prints them.
template <class Stats, class Reader, class Format>
int report_stats(const TopicOptions& o, StopFlag& stop, std::mutex& mutex, Stats& stats, const Reader& reader,
                 Format&& format) {
  return report_loop(stop, o.count, [&] {
    decltype(stats.report(0)) r;
    {
      std::lock_guard lock(mutex);
      r = stats.report(monotonic_ns());
    }
    print_incompatible(o.topic, reader.incompatible());
    return format(r, reader.matched_writers());
  });
}

int run_hz(const TopicOptions& o) {
  return watch_topic(o, [&](const KnownTopic& t, MonitorParticipant& participant, StopFlag& stop, auto tag) {
    using T = typename decltype(tag)::type;
    std::mutex mutex;
    HzStats stats(o.window_s);
    MonitorReader<T> reader(participant, o.topic, exclusive_ownership(t), late_joiner(t),
                            [&](const T& s, const dds::SampleInfo& info) {
                              const std::int64_t now = monotonic_ns();
                              std::lock_guard lock(mutex);
                              stats.add(now, writer_key(info), s.seq());
                            });
    return report_stats(o, stop, mutex, stats, reader, [&](const HzReport& r, int matched) {
      return format_hz(o.topic, r, o.window_s, matched);
    });
  });
}

int run_delay(const TopicOptions& o) {
  return watch_topic(o, [&](const KnownTopic& t, MonitorParticipant& participant, StopFlag& stop, auto tag) {
    using T = typename decltype(tag)::type;
    constexpr bool has_origin = requires(const T& s) { s.origin_ns(); };
    std::mutex mutex;
    DelayStats stats(o.window_s, has_origin);
    MonitorReader<T> reader(participant, o.topic, exclusive_ownership(t), late_joiner(t),
                            [&](const T& s, const dds::SampleInfo&) {
                              const std::int64_t now = realtime_ns();
                              std::optional<std::int64_t> origin;
                              if constexpr (has_origin) {
                                // origin_ns 0: nothing from mocap went into this sample yet.
                                if (s.origin_ns() != 0) origin = now - static_cast<std::int64_t>(s.origin_ns());
                              }
                              const std::int64_t stamp_delay = now - static_cast<std::int64_t>(s.stamp_ns());
                              const std::int64_t t_mono = monotonic_ns();
                              std::lock_guard lock(mutex);
                              stats.add(t_mono, stamp_delay, origin);
                            });
    return report_stats(o, stop, mutex, stats, reader, [&](const DelayReport& r, int matched) {
      return format_delay(o.topic, r, o.window_s, matched);
    });
  });
}

int run_echo(const TopicOptions& o) {
  return watch_topic(o, [&](const KnownTopic& t, MonitorParticipant& participant, StopFlag& stop, auto tag) {
    using T = typename decltype(tag)::type;
    // The listener only formats and queues; printing (a terminal or pipe that may block) happens
    // here, so a slow consumer loses samples in this tool, never in the publisher.
    constexpr std::size_t kMaxQueued = 1024;
    std::deque<std::string> queue;
    std::uint64_t skipped = 0;
    MonitorReader<T> reader(participant, o.topic, exclusive_ownership(t), late_joiner(t), [&](const T& s, const dds::SampleInfo&) {
      std::string text = to_yaml(s);
      {
        std::lock_guard lock(stop.mutex);
        if (queue.size() >= kMaxQueued) {
          ++skipped;
          return;
        }
        queue.push_back(std::move(text));
      }
      stop.cv.notify_all();
    });
    bool incompatible_said = false;
    while (true) {
      std::deque<std::string> ready;
      std::uint64_t skipped_now = 0;
      {
        std::unique_lock lock(stop.mutex);
        stop.cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return stop.stop.load() || !queue.empty(); });
        if (stop.stop.load()) break;
        ready.swap(queue);
        std::swap(skipped_now, skipped);
      }
      if (!incompatible_said && reader.incompatible() > 0) {
        print_incompatible(o.topic, reader.incompatible());
        incompatible_said = true;
      }
      if (skipped_now > 0) std::fprintf(stderr, "swiftlet topic: %llu samples not shown (output too slow)\n",
                                        static_cast<unsigned long long>(skipped_now));
      for (const auto& text : ready) {
        std::fputs(text.c_str(), stdout);
        std::fputs("---\n", stdout);
        if (o.once) {
          std::fflush(stdout);
          return 0;
        }
      }
      std::fflush(stdout);
    }
    return 0;
  });
}

void add_common(CLI::App* cmd, const std::shared_ptr<TopicOptions>& o) {
  cmd->add_option("--domain", o->domain, "DDS domain id (default: SWIFTLET_DOMAIN, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--qos", o->qos_file, "Fast DDS QoS profiles file (default: SWIFTLET_QOS_FILE, else deploy/dds/swiftlet_qos.xml)");
  add_keystore_option(cmd, o->identity);
}

void add_topic_arg(CLI::App* cmd, const std::shared_ptr<TopicOptions>& o) {
  cmd->add_option("topic", o->topic, "topic name (" + known_topic_names() + ")")->required();
}

}  // namespace

void add_topic_command(CLI::App& app) {
  auto o = std::make_shared<TopicOptions>();
  auto* topic = app.add_subcommand("topic", "look at the topics of a running launch: list, hz, delay, echo");
  topic->require_subcommand(1);

  auto* list = topic->add_subcommand("list", "every topic on the domain: type, QoS profile, publishers, subscribers");
  add_common(list, o);
  list->add_option("--wait", o->wait_s, "s to listen to discovery before printing")->check(CLI::Range(0.1, 60.0));
  list->callback([o] { run_verb([&] { return run_list(*o); }); });

  // hz and delay report on a window of samples once a second.
  auto add_reporting = [&](const char* name, const char* what) {
    auto* cmd = topic->add_subcommand(name, what);
    add_topic_arg(cmd, o);
    add_common(cmd, o);
    cmd->add_option("--window", o->window_s, "s of samples each report covers")->check(CLI::Range(0.1, 600.0));
    cmd->add_option("--count", o->count, "reports to print before exiting (default: until Ctrl-C)")
        ->check(CLI::PositiveNumber);
    return cmd;
  };
  add_reporting("hz", "receive rate, interval min/max/std and seq gaps, once a second")
      ->callback([o] { run_verb([&] { return run_hz(*o); }); });
  add_reporting("delay", "now - stamp_ns and now - origin_ns (p50/p99/max), once a second")
      ->callback([o] { run_verb([&] { return run_delay(*o); }); });

  auto* echo = topic->add_subcommand("echo", "every sample as YAML, separated by ---");
  add_topic_arg(echo, o);
  add_common(echo, o);
  echo->add_flag("--once", o->once, "print one sample and exit");
  echo->callback([o] { run_verb([&] { return run_echo(*o); }); });
}

}  // namespace swiftlet::tools
