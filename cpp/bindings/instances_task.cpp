// The general controller's templates for the runtime joint count and the tasks of 3 and 6
// dimensions, compiled once at -O3 (instances.hpp).
#include "instances.hpp"

NSFORCE_TASK_INSTANCES();
