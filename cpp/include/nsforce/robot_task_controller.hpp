// nsforce: RobotTaskController<Robot, N, M>, the general controller driven by one of our models
// (the spatial arm's position and pose tasks, the planar arm's pose task).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nsforce/controller_options.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/robot_task_model.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/task_controller.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// TaskController<N, M> with its model terms from `Robot<N>` (PlanarRobot or SpatialRobot): each
/// step computes the robot's workspace at (q, dq), its TaskModel (fill_task_model()), then the
/// law. The Jacobian derivatives are computed only when the velocity null-space law's secondary
/// task is active. Construction throws std::invalid_argument; step() is noexcept and
/// allocation-free.
template <template <int> class Robot, int N, int M>
class RobotTaskController {
 public:
  using Vector = VectorN<N>;
  using Law = TaskController<N, M>;
  using Command = typename Law::Command;
  using Reference = typename Law::Reference;
  using TaskVector = typename Law::TaskVector;

  /// `characteristic_length` (m, positive and finite): the unit of the angular rows of a pose
  /// task (docs/spatial.md#mixed-units).
  RobotTaskController(const Robot<N>& robot, const ControllerGainsOf<M>& gains,
                      const SecondaryTaskOf<M>& secondary, const ControllerOptions<N>& options,
                      double characteristic_length = kDefaultCharacteristicLength);

  int joint_count() const noexcept { return law_.joint_count(); }
  const Robot<N>& robot() const noexcept { return robot_; }
  const Law& law() const noexcept { return law_; }
  Law& law() noexcept { return law_; }
  const Command& command() const noexcept { return law_.command(); }
  double characteristic_length() const noexcept { return characteristic_length_; }
  /// The model terms of the last step.
  const TaskModel<N, M>& model() const noexcept { return model_; }

  Status set_gains(const ControllerGainsOf<M>& gains) noexcept;
  void reset() noexcept { law_.reset(); }
  void reset(const Vector& applied_torque) noexcept { law_.reset(applied_torque); }

  /// One step at (q, dq) with the measured TCP force (wrench) F_E: TaskController::step() on the
  /// robot's model terms. A state of another length is invalid input (the model is not computed).
  const Command& step(const Vector& q, const Vector& dq, const Reference& reference,
                      const TaskVector& measured_force) noexcept;

 private:
  Robot<N> robot_;
  Law law_;
  typename Robot<N>::Data data_;
  TaskModel<N, M> model_;
  double characteristic_length_;
};

// Defined out of the class, not inline (as TaskController's): an extern template declaration of
// the class then keeps them out of the translation units that only call them.

template <template <int> class Robot, int N, int M>
RobotTaskController<Robot, N, M>::RobotTaskController(const Robot<N>& robot,
                                                      const ControllerGainsOf<M>& gains,
                                                      const SecondaryTaskOf<M>& secondary,
                                                      const ControllerOptions<N>& options,
                                                      double characteristic_length)
    : robot_(robot),
      law_(robot.joint_count(), gains, secondary, options),
      data_(robot.joint_count()),
      model_(robot.joint_count()),
      characteristic_length_(characteristic_length) {
  if (!(std::isfinite(characteristic_length) && characteristic_length > 0.0)) {
    throw std::invalid_argument("characteristic_length must be positive and finite, got " +
                                detail::format_number(characteristic_length));
  }
  copy_joint_limits(robot, model_);
}

template <template <int> class Robot, int N, int M>
Status RobotTaskController<Robot, N, M>::set_gains(const ControllerGainsOf<M>& gains) noexcept {
  return law_.set_gains(gains);
}

template <template <int> class Robot, int N, int M>
auto RobotTaskController<Robot, N, M>::step(const Vector& q, const Vector& dq,
                                            const Reference& reference,
                                            const TaskVector& measured_force) noexcept
    -> const Command& {
  const int n = joint_count();
  if (q.size() == n && dq.size() == n) {
    robot_.compute(q, dq, data_);
    const bool derivatives =
        law_.secondary().active() && law_.options().null_space_law == NullSpaceLaw::velocity;
    fill_task_model(data_, model_, derivatives, characteristic_length_);
  }
  return law_.step(q, dq, model_, reference, measured_force);
}

}  // namespace nsforce
