// uav_sim: the executable. Its shell (src/shells/uav_sim_shell.cpp) binds the node class to DDS;
// bilateral_container runs the same shell in a thread of a shared process.
#include "bilateral_shells/shells.hpp"

int main(int argc, char** argv) { return bilateral::shells::uav_sim_main(argc, argv); }
