// The spatial plant's and closed loop's templates for the runtime joint count, compiled once at -O3
// (instances.hpp), from their headers only; the model's and the general controller's are
// instantiated in instances_model.cpp and instances_task.cpp.
#include "instances.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/pose_trajectory.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/spatial_environment.hpp"
#include "nsforce/spatial_plant.hpp"
#include "nsforce/spatial_simulation.hpp"

NSFORCE_MODEL_INSTANCES(extern);
NSFORCE_TASK_INSTANCES(extern);
NSFORCE_SPATIAL_INSTANCES();
