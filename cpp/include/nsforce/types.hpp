// nsforce: the Eigen aliases (fixed or bounded size) and the status bit set shared by every header.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace nsforce {

/// Dimension of the planar position task, the TCP's (x, y): the default task of the planar arm.
inline constexpr int kTaskDim = 2;

/// The joint count of code compiled once for every arm size (`PlanarRobot<kRuntimeJoints>`,
/// `Controller<kRuntimeJoints>`, ...): the count is the robot's, chosen at run time, up to
/// kMaxRuntimeJoints. Its vectors and matrices keep Eigen's fixed maximum storage, so they live
/// inside their objects and nothing allocates; docs/developing.md#the-runtime-joint-count says when
/// to choose it over a compile-time N.
inline constexpr int kRuntimeJoints = Eigen::Dynamic;
/// The largest joint count of kRuntimeJoints objects. Below Eigen's cache-friendly product
/// threshold (8), so their products stay the small, coefficient-based kind a fixed N gets.
inline constexpr int kMaxRuntimeJoints = 7;

/// N itself, or kMaxRuntimeJoints for kRuntimeJoints: the storage size of a joint vector.
template <int N>
inline constexpr int max_joints = N == kRuntimeJoints ? kMaxRuntimeJoints : N;
/// The joint count of a default-constructed object: N, or 0 (empty) for kRuntimeJoints.
template <int N>
inline constexpr int default_joints = N == kRuntimeJoints ? 0 : N;

/// The joint count of an object whose vectors have `size` entries: N itself for a fixed N (a
/// compile-time constant, so that loops over it unroll as they would over N), `size` for
/// kRuntimeJoints.
template <int N>
constexpr int joint_count_of(Eigen::Index size) noexcept {
  return N == kRuntimeJoints ? static_cast<int>(size) : N;
}

template <int N>
using VectorN = Eigen::Matrix<double, N, 1, Eigen::ColMajor, max_joints<N>, 1>;
template <int N>
using MatrixNN = Eigen::Matrix<double, N, N, Eigen::ColMajor, max_joints<N>, max_joints<N>>;
/// M x N: the Jacobian of an M-dimensional task (M >= 2).
template <int M, int N>
using MatrixMN = Eigen::Matrix<double, M, N, Eigen::ColMajor, M, max_joints<N>>;
/// N x M: a generalized inverse of an M x N task Jacobian.
template <int N, int M>
using MatrixNM = Eigen::Matrix<double, N, M, Eigen::ColMajor, max_joints<N>, M>;
/// Task-space vectors and matrices (M entries, M x M).
template <int M>
using VectorM = Eigen::Matrix<double, M, 1>;
template <int M>
using MatrixMM = Eigen::Matrix<double, M, M>;
/// 2 x N: the planar position task's Jacobian.
template <int N>
using Matrix2N = MatrixMN<kTaskDim, N>;
/// N x 2: a generalized inverse of it.
template <int N>
using MatrixN2 = MatrixNM<N, kTaskDim>;
using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

/// Bit set reported by every real-time call. Values are part of the public API
/// (Python: `nsforce.Status`, an `enum.IntFlag` with the same values).
enum class Status : std::uint32_t {
  ok = 0,
  invalid_input = 1,         ///< non-finite or out-of-limit input; a safe torque was returned
  near_singular = 2,         ///< J H^-1 J^T is ill-conditioned (warning threshold reached)
  saturated = 4,             ///< a torque or torque-rate limit was active
  factorization_failed = 8,  ///< a Cholesky factorisation failed or gave non-finite values
};

constexpr Status operator|(Status a, Status b) noexcept {
  return static_cast<Status>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
constexpr Status operator&(Status a, Status b) noexcept {
  return static_cast<Status>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
constexpr Status& operator|=(Status& a, Status b) noexcept { return a = a | b; }
/// True when any bit of `flag` is set in `status`.
constexpr bool has(Status status, Status flag) noexcept {
  return (static_cast<std::uint32_t>(status) & static_cast<std::uint32_t>(flag)) != 0U;
}

/// One entry of status_flags: the flag's name (as in Status) and its value.
struct StatusFlag {
  const char* name;
  Status value;
};

/// Every Status value with its name, `ok` first, in increasing order: the one list the bindings
/// expose (Python: `nsforce._core.STATUS_FLAGS`, from which `nsforce.Status` is built).
inline constexpr std::array<StatusFlag, 5> status_flags = {{
    {"ok", Status::ok},
    {"invalid_input", Status::invalid_input},
    {"near_singular", Status::near_singular},
    {"saturated", Status::saturated},
    {"factorization_failed", Status::factorization_failed},
}};

/// Choice of generalized inverse used for the task / null-space split.
enum class InverseType : std::uint8_t {
  dynamically_consistent = 0,  ///< Jbar = H^-1 J^T (J H^-1 J^T)^-1 (paper eq. 8)
  moore_penrose = 1,           ///< J+ = J^T (J J^T)^-1
};

}  // namespace nsforce
