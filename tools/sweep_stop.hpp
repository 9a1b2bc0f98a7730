#pragma once
// Stopping a sweep: SIGINT/SIGTERM set a flag and forward SIGTERM to the running children, so an
// interrupted sweep leaves no case running behind it (kill -9 is covered by PR_SET_PDEATHSIG).
#include <sys/types.h>

namespace icesim::tools {

void install_stop_handlers();
bool stop_requested();
int stop_signal();  // the signal that asked to stop, 0 when none
// Children the handler forwards the signal to (at most 256 at once).
void track_child(pid_t pid);
void untrack_child(pid_t pid);

}  // namespace icesim::tools
