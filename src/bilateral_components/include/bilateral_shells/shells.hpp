// The components' DDS shells as functions: each executable's main() is one call, and
// bilateral_container (or bench_latency --composed) runs several of them in threads of one
// process, each with its own participant (Fast DDS then delivers between them intra-process).
// Each returns the exit code of its executable; all stop on the process's shutdown request.
#pragma once
#include <functional>
#include <string>

namespace bilateral::shells {

int uav_sim_main(int argc, char** argv);
int path_generator_main(int argc, char** argv);
int setpoint_selector_main(int argc, char** argv);
int position_controller_main(int argc, char** argv);
int parameter_handler_main(int argc, char** argv);
int task_manager_main(int argc, char** argv);
int feedback_generator_main(int argc, char** argv);
int operator_sim_main(int argc, char** argv);

/// The shell of a component by name (nullptr if there is none).
using Main = int (*)(int, char**);
Main find(const std::string& component);
/// The names find() knows.
const char* const* names();

}  // namespace bilateral::shells
