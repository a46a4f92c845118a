#pragma once
// SIGINT and SIGTERM end roost-agent cleanly: the handler only records the signal, and the agent's loop
// (which never waits longer than a fraction of a second at a time) sees it, closes the connection, and
// returns, so the CPU report, the belief log and the record are written as when the server closes.

namespace roost::agent {

// Installs the handler for SIGINT and SIGTERM (a second signal of either kind ends the process at once).
void installStopSignalHandlers();
// The signal that asked the agent to stop, or 0.
int pendingStopSignal();

}  // namespace roost::agent
