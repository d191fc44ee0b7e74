// The main() of every check executable: runs the tests registered by its test_*.cpp file.
#include "check.hpp"

NSFORCE_CHECK_MAIN
