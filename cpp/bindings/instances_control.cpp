// The controller's and the closed loop's templates for the runtime joint count, compiled once at
// -O3 (instances.hpp), from their headers only; the model's are instantiated in
// instances_model.cpp.
#include "instances.hpp"
#include "nsforce/batch.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/metrics.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/spatial_robot.hpp"

NSFORCE_MODEL_INSTANCES(extern);
NSFORCE_CONTROL_INSTANCES();
