// How the nodes of one simulated trial are made from the configuration, the plan and the seeds:
// the lockstep runner (Monte Carlo) and the node replay (node_replay: a live recording fed through
// the node objects) both make them here, so neither can run a node differently from the other,
// and both run the classes the executables run.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"
#include "bilateral_nodes/path_generator_node.hpp"
#include "bilateral_nodes/position_controller_node.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"
#include "bilateral_nodes/task_manager_node.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace bilateral::app {

struct TrialNodes {
  const Scenario& sc;
  const LockstepConfig& cfg;
  TrialPlan plan;             // the UAV's start and the operator's targets
  uint64_t sim_seed = 0;      // the model's disturbances
  int initial_level = -1;     // the parameter handler's first r_s level (-1: its configured one)
  double operator_start = 0;  // when the simulated operator starts (its start delay runs from here)
  nodes::Stamper stamp = nodes::stamp_from_seconds;
  std::string uav = "/";  // its name on /fleet/position (a fleet: its namespace)

  std::unique_ptr<nodes::UavSimNode> uav_sim(nodes::UavSimNode::Outputs o) const {
    return std::make_unique<nodes::UavSimNode>(sc, cfg.sim, sim_seed, plan.start, std::move(o), stamp);
  }
  std::unique_ptr<nodes::PathGeneratorNode> path_generator(nodes::PathGeneratorNode::Outputs o) const {
    return std::make_unique<nodes::PathGeneratorNode>(sc, cfg.planner, std::move(o), stamp, uav);
  }
  std::unique_ptr<nodes::SetpointSelectorNode> setpoint_selector(nodes::SetpointSelectorNode::Outputs o) const {
    return std::make_unique<nodes::SetpointSelectorNode>(sc, cfg.selector, std::move(o), stamp, uav);
  }
  std::unique_ptr<nodes::PositionControllerNode> position_controller(nodes::PositionControllerNode::Outputs o) const {
    return std::make_unique<nodes::PositionControllerNode>(cfg.controller, &sc.map, std::move(o));
  }
  std::unique_ptr<nodes::ParameterHandlerNode> parameter_handler(nodes::ParameterHandlerNode::Outputs o) const {
    ParameterHandlerConfig c = cfg.parameter_handler;
    if (initial_level >= 0) c.params.initial_level = initial_level;
    return std::make_unique<nodes::ParameterHandlerNode>(c, std::move(o), stamp);
  }
  std::unique_ptr<nodes::FeedbackGeneratorNode> feedback_generator(nodes::FeedbackGeneratorNode::Outputs o) const {
    return std::make_unique<nodes::FeedbackGeneratorNode>(cfg.feedback, std::move(o), stamp);
  }
  std::unique_ptr<nodes::TaskManagerNode> task_manager(nodes::TaskManagerNode::Outputs o) const {
    return std::make_unique<nodes::TaskManagerNode>(cfg.task_manager, std::move(o), stamp);
  }
  std::unique_ptr<nodes::OperatorSimNode> operator_sim(nodes::OperatorSimNode::Outputs o) const {
    return std::make_unique<nodes::OperatorSimNode>(sc, cfg.op, plan, false, std::move(o), stamp, operator_start);
  }
};

}  // namespace bilateral::app
