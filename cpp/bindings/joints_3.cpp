// The bindings of the 3-joint planar arm: joint_count.hpp's templates for N = 3.
#include "joint_count.hpp"

template void nsforce::bindings::bind_joint_count<3>(pybind11::module_& module);
