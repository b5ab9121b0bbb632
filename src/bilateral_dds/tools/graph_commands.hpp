// bilateral_topic's ROS 2 graph commands (nodes, node info, param ...): graph_commands.cpp.
#pragma once
#include <string>
#include <vector>

#include "bilateral_dds/node.hpp"

namespace bilateral::dds {

bool is_graph_command(const std::string& command);
/// args: the command and its words ("param", "set", "/setpoint_selector", "r_max", "0.4").
/// Returns the exit code (0 done, 1 not found / refused / no answer); std::invalid_argument for
/// a malformed command line (the caller exits 2).
int run_graph_command(NodeOptions options, const std::vector<std::string>& args, double timeout_s, bool json);

}  // namespace bilateral::dds
