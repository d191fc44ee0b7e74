// Consumer check: the installed headers compile, and PlanarRobot<4>::paper().mass_matrix(q) agrees
// with a matrix computed elsewhere (by the Python test, from the kinetic energy of the links).
//
//   app q1 q2 q3 q4 H11 H12 H13 H14 H21 ... H44      (joint angles in rad, H row-major in kg m^2)
//
// Exit code 0 when ||H(q) - H_expected|| <= 1e-12 ||H_expected|| (Frobenius norms), 1 when they
// differ, 2 on bad arguments.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nsforce/nsforce.hpp>
#include <string>

namespace {

bool parse(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

}  // namespace

int main(int argc, char** argv) {
  constexpr int kJoints = 4;
  constexpr int kArguments = kJoints + kJoints * kJoints;
  if (argc != 1 + kArguments) {
    std::cerr << "usage: " << argv[0] << " q1..q4 H11 H12 ... H44 (" << kArguments
              << " numbers, H row-major)\n";
    return 2;
  }
  nsforce::VectorN<kJoints> q;
  nsforce::MatrixNN<kJoints> expected;
  for (int i = 0; i < kArguments; ++i) {
    double value = 0.0;
    if (!parse(argv[1 + i], value)) {
      std::cerr << "not a finite number: '" << argv[1 + i] << "'\n";
      return 2;
    }
    if (i < kJoints) {
      q(i) = value;
    } else {
      expected((i - kJoints) / kJoints, (i - kJoints) % kJoints) = value;
    }
  }

  const auto robot = nsforce::PlanarRobot<kJoints>::paper();
  const nsforce::MatrixNN<kJoints> mass = robot.mass_matrix(q);
  const double error = (mass - expected).norm();
  const double relative = error / expected.norm();
  std::cout.precision(17);
  std::cout << "H(q) =\n"
            << mass << "\nexpected =\n"
            << expected << "\nrelative error " << relative << '\n';
  const bool agree = relative <= 1e-12;
  std::cout << (agree ? "agree" : "DIFFER") << '\n';
  return agree ? 0 : 1;
}
