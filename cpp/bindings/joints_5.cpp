// The bindings of the 5-joint planar arm: joint_count.hpp's templates for N = 5.
#include "joint_count.hpp"

template void nsforce::bindings::bind_joint_count<5>(pybind11::module_& module);
