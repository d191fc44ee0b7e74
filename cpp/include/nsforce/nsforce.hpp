// nsforce: umbrella header. Force control of redundant robots in unstructured environments.
#pragma once

#include "nsforce/batch.hpp"
#include "nsforce/cholesky.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/types.hpp"
