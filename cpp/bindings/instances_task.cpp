// The general controller's templates for the runtime joint count and the tasks of 3 and 6
// dimensions, compiled once at -O3 (instances.hpp), from their headers only; the model's are
// instantiated in instances_model.cpp.
#include "instances.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/robot_task_controller.hpp"

NSFORCE_MODEL_INSTANCES(extern);
NSFORCE_TASK_INSTANCES();
