// nsforce: umbrella header. Force control of redundant robots in unstructured environments.
#pragma once

#include "nsforce/decomposition.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"
