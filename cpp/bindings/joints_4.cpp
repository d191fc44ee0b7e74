// The bindings of the 4-joint planar arm: joint_count.hpp's templates for N = 4.
#include "joint_count.hpp"

template void nsforce::bindings::bind_joint_count<4>(pybind11::module_& module);
