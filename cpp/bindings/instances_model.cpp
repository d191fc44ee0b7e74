// The arm model's templates for the runtime joint count, compiled once at -O3 (instances.hpp).
#include "instances.hpp"

NSFORCE_MODEL_INSTANCES();
