// The bindings of the 7-joint planar arm: joint_count.hpp's templates for N = 7.
#include "joint_count.hpp"

template void nsforce::bindings::bind_joint_count<7>(pybind11::module_& module);
