#pragma once

namespace roost::sim {

// Initialises ODE once per process (dInitODE2 on first use, dCloseODE at exit) and allocates ODE's
// per-thread data for the calling thread. Call before any ODE use on a thread; cheap after the first call.
void ensureOde();

}  // namespace roost::sim
