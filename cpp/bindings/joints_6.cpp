// The bindings of the 6-joint planar arm: joint_count.hpp's templates for N = 6.
#include "joint_count.hpp"

template void nsforce::bindings::bind_joint_count<6>(pybind11::module_& module);
