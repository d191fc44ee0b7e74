// The nsforce templates the extension calls, for the runtime joint count (kRuntimeJoints), in four
// lists: the arm model, the controller with the closed loop, the general controller of the
// other tasks (planar pose, spatial position and pose), and the spatial plant with its closed loop.
// instances_model.cpp, instances_control.cpp, instances_task.cpp and instances_spatial.cpp compile
// them (at -O3, without pybind11), each including only the headers its list needs; the binding
// sources see every list as explicit instantiation declarations (extern template, bindings.hpp), so
// they call them instead of compiling them again, and the bindings' own glue builds at -Og
// (docs/developing.md#build-time). This header only defines the lists: whoever expands one includes
// its headers first.
#pragma once

// NSFORCE_MODEL_INSTANCES(extern) declares, NSFORCE_MODEL_INSTANCES() defines.
#define NSFORCE_MODEL_INSTANCES(KEYWORD)                                                           \
  KEYWORD template struct nsforce::RobotData<nsforce::kRuntimeJoints>;                             \
  KEYWORD template class nsforce::PlanarRobot<nsforce::kRuntimeJoints>;                            \
  KEYWORD template struct nsforce::SpatialRobotData<nsforce::kRuntimeJoints>;                      \
  KEYWORD template class nsforce::SpatialRobot<nsforce::kRuntimeJoints>;                           \
  KEYWORD template class nsforce::Cholesky<nsforce::kRuntimeJoints>;                               \
  KEYWORD template class nsforce::Decomposition<nsforce::kRuntimeJoints>;                          \
  KEYWORD template struct nsforce::SecondaryTaskTerms<nsforce::kRuntimeJoints>;                    \
  KEYWORD template struct nsforce::NullSpaceReference<nsforce::kRuntimeJoints>;                    \
  KEYWORD template struct nsforce::InitialPose<nsforce::kRuntimeJoints>;                           \
  KEYWORD template nsforce::InitialPose<nsforce::kRuntimeJoints> nsforce::initial_pose(            \
      const PlanarRobot<kRuntimeJoints>&, const SecondaryTask&, const Vector2&,                    \
      const VectorN<kRuntimeJoints>&, const InitialPoseSettings&);                                 \
  KEYWORD template double nsforce::torque_cost(const PlanarRobot<kRuntimeJoints>&,                 \
                                               const VectorN<kRuntimeJoints>&,                     \
                                               const Vector2&) noexcept;                           \
  KEYWORD template nsforce::VectorN<nsforce::kRuntimeJoints> nsforce::torque_cost_gradient(        \
      const PlanarRobot<kRuntimeJoints>&, const VectorN<kRuntimeJoints>&,                          \
      const Vector2&) noexcept;                                                                    \
  KEYWORD template double nsforce::manipulability(const PlanarRobot<kRuntimeJoints>&,              \
                                                  const VectorN<kRuntimeJoints>&) noexcept;        \
  KEYWORD template nsforce::VectorN<nsforce::kRuntimeJoints> nsforce::manipulability_gradient(     \
      const PlanarRobot<kRuntimeJoints>&, const VectorN<kRuntimeJoints>&) noexcept

// NSFORCE_CONTROL_INSTANCES(extern) declares, NSFORCE_CONTROL_INSTANCES() defines.
#define NSFORCE_CONTROL_INSTANCES(KEYWORD)                                                         \
  KEYWORD template struct nsforce::ControllerOptions<nsforce::kRuntimeJoints>;                     \
  KEYWORD template struct nsforce::ControlCommand<nsforce::kRuntimeJoints>;                        \
  KEYWORD template class nsforce::Controller<nsforce::kRuntimeJoints>;                             \
  KEYWORD template struct nsforce::ContactForces<nsforce::kRuntimeJoints>;                         \
  KEYWORD template nsforce::ContactForces<nsforce::kRuntimeJoints>                                 \
  nsforce::Environment::make_forces<nsforce::kRuntimeJoints>(int) const;                           \
  KEYWORD template void nsforce::Environment::evaluate<nsforce::kRuntimeJoints>(                   \
      const PlanarRobot<kRuntimeJoints>&, const RobotData<kRuntimeJoints>&,                        \
      ContactForces<kRuntimeJoints>&) const noexcept;                                              \
  KEYWORD template class nsforce::Plant<nsforce::kRuntimeJoints>;                                  \
  KEYWORD template struct nsforce::SimulationLog<nsforce::kRuntimeJoints>;                         \
  KEYWORD template void nsforce::simulate(Controller<kRuntimeJoints>&, Plant<kRuntimeJoints>&,     \
                                          const Trajectory&, const VectorN<kRuntimeJoints>&,       \
                                          const VectorN<kRuntimeJoints>&,                          \
                                          const SimulationSettings&,                               \
                                          SimulationLog<kRuntimeJoints>&);                         \
  KEYWORD template nsforce::Metrics nsforce::compute_metrics(                                      \
      const SimulationLog<kRuntimeJoints>&, const Trajectory&, const SimulationSettings&);         \
  KEYWORD template void nsforce::simulate_batch(const std::vector<BatchJob<kRuntimeJoints>>&,      \
                                                std::vector<BatchResult<kRuntimeJoints>>&,         \
                                                const BatchOptions&)

// NSFORCE_TASK_INSTANCES(extern) declares, NSFORCE_TASK_INSTANCES() defines: the tasks of 3 and 6
// dimensions (the planar arm's position task, M = 2, is the list above).
#define NSFORCE_TASK_INSTANCES(KEYWORD)                                                            \
  KEYWORD template struct nsforce::ControllerGainsOf<3>;                                           \
  KEYWORD template struct nsforce::ControllerGainsOf<6>;                                           \
  KEYWORD template const char* nsforce::detail::gains_problem<3>(                                  \
      const ControllerGainsOf<3>&) noexcept;                                                       \
  KEYWORD template const char* nsforce::detail::gains_problem<6>(                                  \
      const ControllerGainsOf<6>&) noexcept;                                                       \
  KEYWORD template void nsforce::fill_task_model(                                                  \
      const RobotData<kRuntimeJoints>&, TaskModel<kRuntimeJoints, 3>&, bool, double) noexcept;     \
  KEYWORD template void nsforce::fill_task_model(const SpatialRobotData<kRuntimeJoints>&,          \
                                                 TaskModel<kRuntimeJoints, 3>&, bool,              \
                                                 double) noexcept;                                 \
  KEYWORD template void nsforce::fill_task_model(const SpatialRobotData<kRuntimeJoints>&,          \
                                                 TaskModel<kRuntimeJoints, 6>&, bool,              \
                                                 double) noexcept;                                 \
  KEYWORD template class nsforce::Decomposition<nsforce::kRuntimeJoints, 3>;                       \
  KEYWORD template class nsforce::Decomposition<nsforce::kRuntimeJoints, 6>;                       \
  KEYWORD template struct nsforce::TaskModel<nsforce::kRuntimeJoints, 3>;                          \
  KEYWORD template struct nsforce::TaskModel<nsforce::kRuntimeJoints, 6>;                          \
  KEYWORD template struct nsforce::ControlCommand<nsforce::kRuntimeJoints, 3>;                     \
  KEYWORD template struct nsforce::ControlCommand<nsforce::kRuntimeJoints, 6>;                     \
  KEYWORD template class nsforce::TaskController<nsforce::kRuntimeJoints, 3>;                      \
  KEYWORD template class nsforce::TaskController<nsforce::kRuntimeJoints, 6>;                      \
  KEYWORD template class nsforce::RobotTaskController<nsforce::PlanarRobot,                        \
                                                      nsforce::kRuntimeJoints, 3>;                 \
  KEYWORD template class nsforce::RobotTaskController<nsforce::SpatialRobot,                       \
                                                      nsforce::kRuntimeJoints, 3>;                 \
  KEYWORD template class nsforce::RobotTaskController<nsforce::SpatialRobot,                       \
                                                      nsforce::kRuntimeJoints, 6>

// NSFORCE_SPATIAL_INSTANCES(extern) declares, NSFORCE_SPATIAL_INSTANCES() defines: the spatial
// environment, plant and closed loop of the Panda experiment.
#define NSFORCE_SPATIAL_INSTANCES(KEYWORD)                                                         \
  KEYWORD template struct nsforce::SpatialContactForces<nsforce::kRuntimeJoints>;                  \
  KEYWORD template nsforce::SpatialContactForces<nsforce::kRuntimeJoints>                          \
  nsforce::SpatialEnvironment::make_forces<nsforce::kRuntimeJoints>(int) const;                    \
  KEYWORD template void nsforce::SpatialEnvironment::evaluate<nsforce::kRuntimeJoints>(            \
      const SpatialRobot<kRuntimeJoints>&, const SpatialRobotData<kRuntimeJoints>&,                \
      SpatialContactForces<kRuntimeJoints>&) const noexcept;                                       \
  KEYWORD template class nsforce::SpatialPlant<nsforce::kRuntimeJoints>;                           \
  KEYWORD template struct nsforce::SpatialSimulationLog<nsforce::kRuntimeJoints>;                  \
  KEYWORD template void nsforce::simulate_spatial<nsforce::kRuntimeJoints, 3>(                     \
      RobotTaskController<SpatialRobot, kRuntimeJoints, 3>&, SpatialPlant<kRuntimeJoints>&,        \
      const PoseTrajectory&, const VectorN<kRuntimeJoints>&, const VectorN<kRuntimeJoints>&,       \
      const SimulationSettings&, SpatialSimulationLog<kRuntimeJoints>&);                           \
  KEYWORD template void nsforce::simulate_spatial<nsforce::kRuntimeJoints, 6>(                     \
      RobotTaskController<SpatialRobot, kRuntimeJoints, 6>&, SpatialPlant<kRuntimeJoints>&,        \
      const PoseTrajectory&, const VectorN<kRuntimeJoints>&, const VectorN<kRuntimeJoints>&,       \
      const SimulationSettings&, SpatialSimulationLog<kRuntimeJoints>&)

#define NSFORCE_REAL_ROBOT_INSTANCES(KEYWORD)                                                      \
  KEYWORD template class nsforce::DrivePlant<nsforce::Plant<nsforce::kRuntimeJoints>>;             \
  KEYWORD template struct nsforce::RealRobotLog<nsforce::kRuntimeJoints>;                          \
  KEYWORD template void nsforce::simulate_real_robot(                                              \
      Controller<kRuntimeJoints>&, const Plant<kRuntimeJoints>&,                                   \
      const RealRobotEffects<kRuntimeJoints>&, const Trajectory&, const VectorN<kRuntimeJoints>&,  \
      const SimulationSettings&, RealRobotLog<kRuntimeJoints>&)
