#pragma once

namespace roost::sim {

// Initialises ODE once per process (dInitODE2 on first use, dCloseODE at exit) and allocates ODE's
// per-thread data for the calling thread (released when the thread ends). Call before any ODE use on a
// thread; cheap after the first call. Simulation calls it in its constructor and in every entry point that
// steps or builds bodies, so a Simulation can be created and driven from any thread.
void ensureOde();

}  // namespace roost::sim
