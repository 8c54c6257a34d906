#pragma once
// The ODE handles the stand-in holds, and the once-per-process library set-up.
#include <ode/ode.h>

namespace ssl::standin {

// dInitODE2 and the per-thread data ODE needs on every thread that steps a world.
void ensure_ode_initialised();

}  // namespace ssl::standin
