// position_controller: the executable. Its shell (src/shells/position_controller_shell.cpp) binds the node class to
// DDS; bilateral_container runs the same shell in a thread of a shared process.
#include "bilateral_shells/shells.hpp"

int main(int argc, char** argv) { return bilateral::shells::position_controller_main(argc, argv); }
