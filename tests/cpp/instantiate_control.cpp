// Part of the check test_instantiation (see test_instantiation.cpp): the controller, the plant, the
// environment's contact model and the closed-loop types instantiated explicitly for the smallest
// and the largest joint count the bindings compile (3 and 7), so that every member compiles under
// the strict warnings, not only the members some test happens to call.
#include <type_traits>
#include <utility>

#include "nsforce/controller.hpp"
#include "nsforce/controller_options.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/simulation_log.hpp"

template class nsforce::Controller<3>;
template class nsforce::Controller<7>;
template struct nsforce::ControllerOptions<3>;
template struct nsforce::ControllerOptions<7>;
template struct nsforce::ControlCommand<3>;
template struct nsforce::ControlCommand<7>;

template class nsforce::Plant<3>;
template class nsforce::Plant<7>;

template struct nsforce::ContactForces<3>;
template struct nsforce::ContactForces<7>;
template nsforce::ContactForces<3> nsforce::Environment::make_forces<3>(int) const;
template nsforce::ContactForces<7> nsforce::Environment::make_forces<7>(int) const;
template void nsforce::Environment::evaluate<3>(const PlanarRobot<3>&, const RobotData<3>&,
                                                ContactForces<3>&) const noexcept;
template void nsforce::Environment::evaluate<7>(const PlanarRobot<7>&, const RobotData<7>&,
                                                ContactForces<7>&) const noexcept;

template struct nsforce::SimulationLog<3>;
template struct nsforce::SimulationLog<7>;
template struct nsforce::InitialPose<3>;
template struct nsforce::InitialPose<7>;

namespace {

// What these sizes promise besides compiling: the per-step calls are noexcept (docs/realtime.md),
// and the controller and the plant copy (the batch runs each job on copies).
template <int N>
constexpr bool real_time_calls_are_noexcept() {
  using Vector = nsforce::VectorN<N>;
  return noexcept(std::declval<nsforce::Controller<N>&>().step(
             std::declval<const Vector&>(), std::declval<const Vector&>(),
             std::declval<const nsforce::TaskReference&>(),
             std::declval<const nsforce::Vector2&>())) &&
         noexcept(std::declval<nsforce::Plant<N>&>().step(
             std::declval<Vector&>(), std::declval<Vector&>(), std::declval<const Vector&>()));
}

static_assert(real_time_calls_are_noexcept<3>() && real_time_calls_are_noexcept<7>());
static_assert(std::is_copy_constructible_v<nsforce::Controller<3>> &&
              std::is_copy_constructible_v<nsforce::Controller<7>>);
static_assert(std::is_copy_constructible_v<nsforce::Plant<3>> &&
              std::is_copy_constructible_v<nsforce::Plant<7>>);

}  // namespace
