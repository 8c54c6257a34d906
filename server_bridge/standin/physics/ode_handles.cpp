#include "server_bridge/standin/physics/ode_handles.hpp"

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "core/logging/logging.hpp"

namespace ssl::standin {

namespace {
// ODE's solver messages ("LCP internal error", one per failed solve) go to our log rather than
// to stderr; what a failure does to a robot is logged by the simulation (PhysicsWorld's guard).
void ode_message(int number, const char* format, va_list args) {
  char text[256];
  std::vsnprintf(text, sizeof text, format, args);
  core::logger("ode")->debug("ODE message {}: {}", number, text);
}
}  // namespace

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(ode_message);
  });
  // Cheap when already done for this thread.
  dAllocateODEDataForThread(dAllocateMaskAll);
}

}  // namespace ssl::standin
