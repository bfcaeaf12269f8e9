#include "tools/launch/hosted_component.hpp"

#include <iostream>
#include <map>

namespace swiftlet::launch {

ComponentEntry component_entry(const std::string& executable) {
  for (const auto& [name, entry] : component_entries()) {
    if (name == executable) return entry;
  }
  return nullptr;
}

HostedComponent::HostedComponent(ComponentEntry entry, std::vector<std::string> argv) : argv_(std::move(argv)) {
  thread_ = std::thread([this, entry] {
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    int code = 1;
    try {
      code = entry(static_cast<int>(argv_.size()), args.data(), &hosted_);
    } catch (const std::exception& e) {
      std::cerr << "launch: " << argv_.front() << ": " << e.what() << "\n";
    } catch (...) {
      std::cerr << "launch: " << argv_.front() << ": an exception that is no std::exception\n";
    }
    std::lock_guard lock(mutex_);
    status_ = ExitStatus{true, code, 0};
    ended_cv_.notify_all();
  });
}

HostedComponent::~HostedComponent() { terminate(); }

std::optional<ExitStatus> HostedComponent::poll() {
  std::lock_guard lock(mutex_);
  return status_;
}

ExitStatus HostedComponent::terminate(std::chrono::milliseconds grace) {
  request_stop();
  {
    std::unique_lock lock(mutex_);
    if (!ended_cv_.wait_for(lock, grace, [&] { return status_.has_value(); })) {
      std::cerr << "launch: " << argv_.front() << " did not stop within " << grace.count() << " ms; waiting for it\n";
    }
  }
  if (thread_.joinable()) thread_.join();
  return *status_;
}

}  // namespace swiftlet::launch
