// The arm model's templates for the runtime joint count, compiled once at -O3 (instances.hpp),
// from the model's headers only.
#include "instances.hpp"
#include "nsforce/cholesky.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/drive_plant.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/real_robot_simulation.hpp"
#include "nsforce/spatial_robot.hpp"

NSFORCE_MODEL_INSTANCES();
NSFORCE_REAL_ROBOT_INSTANCES();
