#pragma once
// The controller variants behind one interface, so that the node and the tests can swap them:
// "bangbang", "bangbang-comp" (with transition compensation) and "pid".
// No DDS: Eigen and the standard library only; the node does the topics.

#include <memory>
#include <string_view>

#include "components/guidance/params.hpp"
#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

class Controller {
 public:
  virtual ~Controller() = default;
  /// command = controller.update(state, target); t_s is the sample time (s).
  virtual GuidanceOutput update(const GuidanceState& state, const Target& target, double t_s) = 0;
  virtual void reset() = 0;
  /// The variant name, as in params.controller.
  virtual std::string_view name() const = 0;
};

/// The variant params.controller names. params must be valid (swiftlet::params::check).
std::unique_ptr<Controller> make_controller(const GuidanceParams& params);

}  // namespace swiftlet::guidance
