#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

std::string_view to_string(Axis a) { return a == Axis::X ? "x" : "y"; }

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::Accelerate: return "accelerate";
    case Mode::Transition: return "transition";
    case Mode::Brake: return "brake";
    case Mode::Pid: return "pid";
    case Mode::Hold: return "hold";
  }
  return "unknown";
}

std::string_view to_string(Reason r) {
  switch (r) {
    case Reason::Nominal: return "nominal";
    case Reason::MovingAway: return "moving_away";
    case Reason::TooFastToStop: return "too_fast_to_stop";
    case Reason::DesiredSpeedClamped: return "desired_speed_clamped";
    case Reason::DesiredSpeedUnreachable: return "desired_speed_unreachable";
    case Reason::BrakingEarly: return "braking_early";
    case Reason::TransitionPaused: return "transition_paused";
    case Reason::PidHandover: return "pid_handover";
    case Reason::ZeroLengthLeg: return "zero_length_leg";
    case Reason::InvalidState: return "invalid_state";
    case Reason::InvalidTarget: return "invalid_target";
    case Reason::SolverFailed: return "solver_failed";
  }
  return "unknown";
}

}  // namespace swiftlet::guidance
