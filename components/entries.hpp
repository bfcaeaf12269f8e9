#pragma once
// Every component's entry point, named once. Each is the main() of its own executable
// (components/main.cpp) and what `swiftlet launch --compose` runs on a thread of the launcher
// (hosted not null). A node defines its `<name>_main` with component_main (common/component.hpp).
// Declarations only: each component's code stays in its own folder.

#include <string>
#include <utility>
#include <vector>

namespace swiftlet {

struct Hosted;
using ComponentEntry = int (*)(int argc, char** argv, Hosted* hosted);

/// X(name) for every component; the executable is swiftlet_<name>, the entry point <name>_main.
#define SWIFTLET_COMPONENTS(X) X(plant) X(mocap) X(natnet) X(estimator) X(guidance) X(attitude) X(recorder)

#define SWIFTLET_DECLARE_ENTRY(name) int name##_main(int argc, char** argv, Hosted* hosted);
SWIFTLET_COMPONENTS(SWIFTLET_DECLARE_ENTRY)
#undef SWIFTLET_DECLARE_ENTRY

/// Every component by name, with its entry point, in pipeline order.
inline const std::vector<std::pair<std::string, ComponentEntry>>& component_entries() {
#define SWIFTLET_ENTRY_ROW(name) {#name, &name##_main},
  static const std::vector<std::pair<std::string, ComponentEntry>> rows{SWIFTLET_COMPONENTS(SWIFTLET_ENTRY_ROW)};
#undef SWIFTLET_ENTRY_ROW
  return rows;
}

}  // namespace swiftlet
