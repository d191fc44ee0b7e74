// nsforce: the task reference the controller tracks at one instant.
#pragma once

#include "nsforce/types.hpp"

namespace nsforce {

/// The task reference at one instant: desired TCP position (m), velocity (m/s), acceleration
/// (m/s^2) and the desired force F_d (N) the TCP exerts on the environment.
struct TaskReference {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
  Vector2 acceleration = Vector2::Zero();
  Vector2 force = Vector2::Zero();
};

}  // namespace nsforce
