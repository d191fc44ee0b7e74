// Every class template of planar_robot.hpp and decomposition.hpp instantiated explicitly for
// N = 2..8, so that all of its code compiles under -Wall -Wextra -Wpedantic -Werror (an implicit
// instantiation compiles only the members it uses), plus a small run-time check of each size.
#include <Eigen/Cholesky>
#include <random>
#include <type_traits>
#include <utility>

#include "check.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/planar_robot.hpp"
#include "support.hpp"

// N = 2..5 here, N = 6..8 in instantiate_6_to_8.cpp (compiled in parallel: explicit instantiation
// costs ~15 s of compile time per N, the longest job of the check build).
template class nsforce::PlanarRobot<2>;
template class nsforce::PlanarRobot<3>;
template class nsforce::PlanarRobot<4>;
template class nsforce::PlanarRobot<5>;

template class nsforce::Decomposition<2>;
template class nsforce::Decomposition<3>;
template class nsforce::Decomposition<4>;
template class nsforce::Decomposition<5>;

template struct nsforce::RobotData<2>;
template struct nsforce::RobotData<3>;
template struct nsforce::RobotData<4>;
template struct nsforce::RobotData<5>;

namespace {

/// Whether PlanarRobot<N>::paper() can be called (design: for N = 4 only).
template <int N, typename = void>
struct has_paper : std::false_type {};
template <int N>
struct has_paper<N, std::void_t<decltype(nsforce::PlanarRobot<N>::paper())>> : std::true_type {};

TEST(instantiation, paper_robot_exists_for_four_joints_only) {
  CHECK(has_paper<4>::value);
  CHECK(!has_paper<2>::value);
  CHECK(!has_paper<3>::value);
  CHECK(!has_paper<5>::value);
  CHECK(!has_paper<8>::value);
  CHECK_EQ(nsforce::PlanarRobot<4>::paper().dof, 4);
}

TEST(instantiation, every_size_computes_a_consistent_decomposition) {
  nsforce_test::for_each_dof<2, 3, 4, 5, 6, 7, 8>([](auto dof) {
    constexpr int N = decltype(dof)::value;
    SCOPED_CONTEXT("N = ", N);
    std::mt19937 generator(90 + N);
    const auto robot =
        nsforce_test::make_robot<N>(nsforce_test::random_parameters(generator, N, true));
    nsforce::VectorN<N> q = nsforce::VectorN<N>::Constant(0.3);
    q(0) = 0.7;
    const nsforce::VectorN<N> dq(nsforce_test::random_rates(generator, N));
    nsforce::RobotData<N> data;
    robot.compute(q, dq, data);
    CHECK(Eigen::LLT<nsforce::MatrixNN<N>>(data.mass_matrix).info() == Eigen::Success);
    nsforce::Decomposition<N> dec;
    REQUIRE(dec.compute(data) == nsforce::Status::ok);
    EXPECT_EIGEN_NEAR(data.jacobian * dec.jbar(), nsforce::Matrix2::Identity(), 1e-12);
    EXPECT_EIGEN_NEAR(dec.nbar() * dec.nbar(), dec.nbar(), 1e-12);
  });
}

}  // namespace
