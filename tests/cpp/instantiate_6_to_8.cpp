// Part of the check test_instantiation (see test_instantiation.cpp): the explicit instantiations
// for N = 6..8, in their own translation unit so that the two halves compile in parallel.
#include <type_traits>

#include "nsforce/decomposition.hpp"
#include "nsforce/planar_robot.hpp"

template class nsforce::PlanarRobot<6>;
template class nsforce::PlanarRobot<7>;
template class nsforce::PlanarRobot<8>;

template class nsforce::Decomposition<6>;
template class nsforce::Decomposition<7>;
template class nsforce::Decomposition<8>;

template struct nsforce::RobotData<6>;
template struct nsforce::RobotData<7>;
template struct nsforce::RobotData<8>;

// The workspaces of these sizes are fixed-size (no heap storage: docs/realtime.md).
static_assert(
    std::is_same_v<decltype(nsforce::RobotData<8>{}.mass_matrix), Eigen::Matrix<double, 8, 8>>);
