# The C++ examples, added by the top level with the checks (NSFORCE_BUILD_TESTS=ON) and built with
# the same strict warnings (nsforce_strict_warnings): they are documentation, so they must compile
# cleanly and run. tests/python/test_cpp_checks.py runs realtime_loop and realtime_loop_spatial.
# Not installed.

add_executable(realtime_loop realtime_loop.cpp)
target_link_libraries(realtime_loop PRIVATE nsforce::nsforce)
nsforce_strict_warnings(realtime_loop)

add_executable(realtime_loop_spatial realtime_loop_spatial.cpp)
target_link_libraries(realtime_loop_spatial PRIVATE nsforce::nsforce)
nsforce_strict_warnings(realtime_loop_spatial)
