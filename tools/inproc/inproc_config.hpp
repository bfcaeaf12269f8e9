#pragma once
// What an `--inproc` run flies: each component's parameters exactly as the run plan gives them
// to its process (its parameter file, the scenario's set:, the run's vehicle file, seed and
// controller, --set), and the checks that refuse what needs processes or DDS. No DDS.

#include "components/attitude/attitude_node_params.hpp"
#include "components/estimator/estimator_node_params.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/mocap/mocap_node_params.hpp"
#include "components/plant/plant_node_params.hpp"
#include "tools/launch/run_plan.hpp"

#include <string>

namespace swiftlet::inproc {

/// The five pipeline components of an in-process run and their instance names.
struct InprocComponents {
  sim::PlantNodeParams plant;
  mocap::MocapNodeParams mocap;
  estimator::EstimatorNodeParams estimator;
  guidance::GuidanceNodeParams guidance;  // with the vehicle's model, PID tuning and transition fit
  attitude::AttitudeNodeParams attitude;
  std::string plant_name, mocap_name, estimator_name, guidance_name, attitude_name;
};

/// Throws params::ParamError naming the scenario and what cannot run in process: a real-time or
/// composed run, a component that is not one of the five (natnet) or a second instance of one (a
/// hot standby), one that starts later, a kill, stop, start, restart, swap or link_down fault, a
/// set fault on another component than the mocap, discovery: server.
void check_inproc(const launch::RunPlan& plan);

/// The components' parameters from the plan's command lines; throws params::ParamError naming
/// the component and the key (as the process would refuse it), or a loop rate that differs from
/// the plant's.
InprocComponents inproc_components(const launch::RunPlan& plan);

/// The mocap parameters after a set fault's key=value, or throws params::ParamError naming the
/// fault when the mocap would refuse it in flight (as MocapNode::set_params does).
mocap::MocapNodeParams mocap_after_set(const mocap::MocapNodeParams& p, const std::string& assignment);

}  // namespace swiftlet::inproc
