// The controller's and the closed loop's templates for the runtime joint count, compiled once at
// -O3 (instances.hpp).
#include "instances.hpp"

NSFORCE_CONTROL_INSTANCES();
