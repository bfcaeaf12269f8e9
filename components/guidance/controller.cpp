#include "components/guidance/controller.hpp"

#include <string>

#include "components/guidance/bangbang.hpp"
#include "components/guidance/pid.hpp"

namespace swiftlet::guidance {
namespace {

class BangBangVariant final : public Controller {
 public:
  explicit BangBangVariant(const GuidanceParams& p) : name_(p.controller), c_(p) {}
  GuidanceOutput update(const GuidanceState& s, const Target& t, double t_s) override { return c_.update(s, t, t_s); }
  void reset() override { c_.reset(); }
  std::string_view name() const override { return name_; }

 private:
  std::string name_;
  BangBangController c_;
};

class PidVariant final : public Controller {
 public:
  explicit PidVariant(const GuidanceParams& p) : c_(p.pid, p.altitude, p.vehicle, p.max_dt_s) {}
  GuidanceOutput update(const GuidanceState& s, const Target& t, double t_s) override { return c_.update(s, t, t_s); }
  void reset() override { c_.reset(); }
  std::string_view name() const override { return "pid"; }

 private:
  PidController c_;
};

}  // namespace

std::unique_ptr<Controller> make_controller(const GuidanceParams& params) {
  if (params.controller == "pid") return std::make_unique<PidVariant>(params);
  return std::make_unique<BangBangVariant>(params);
}

}  // namespace swiftlet::guidance
