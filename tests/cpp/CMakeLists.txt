# The nsforce C++ check suite: one executable per tests/cpp/test_*.cpp, each linked with the harness
# main (check_main.cpp), built with -Wall -Wextra -Wpedantic -Werror and registered with CTest under
# the label "nsforce_check" (tests/python/test_cpp_checks.py builds and runs them from pytest).
#
# Adding a check: drop a file tests/cpp/test_<area>.cpp (TEST(...) cases, no main()) next to this
# one; the glob below picks it up at the next build (CONFIGURE_DEPENDS), and pytest runs it. If it
# needs extra sources or definitions, give them to the glob's loop below, e.g.
#   set(NSFORCE_CHECK_OPTIONS_test_plant SOURCES plant_fixtures.cpp DEFINITIONS NSFORCE_SOMETHING=1)

option(NSFORCE_CHECK_NO_MALLOC
       "Build the checks with EIGEN_RUNTIME_NO_MALLOC (for set_is_malloc_allowed brackets)" OFF)
option(NSFORCE_CHECK_NAN_INIT
       "Build the checks with EIGEN_INITIALIZE_MATRICES_BY_NAN (uninitialised reads are NaN)" OFF)

# Flags of every target here: strict warnings and the Eigen definitions chosen above. They must be
# the same in every translation unit of an executable (Eigen's inline functions depend on them).
function(nsforce_check_flags target)
  target_link_libraries(${target} PRIVATE nsforce::nsforce)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  nsforce_strict_warnings(${target})
  if(NSFORCE_CHECK_NO_MALLOC)
    target_compile_definitions(${target} PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  endif()
  if(NSFORCE_CHECK_NAN_INIT)
    target_compile_definitions(${target} PRIVATE EIGEN_INITIALIZE_MATRICES_BY_NAN)
  endif()
endfunction()

# The harness main, compiled once and linked into every check.
add_library(nsforce_check_main OBJECT check_main.cpp)
nsforce_check_flags(nsforce_check_main)

# nsforce_add_check(<name> [SOURCES <extra sources>...] [DEFINITIONS <definitions>...]
#                   [FORCE_INCLUDE <header>])
# Builds the executable <name> from <name>.cpp (plus SOURCES) and registers the CTest test <name>.
# With DEFINITIONS or FORCE_INCLUDE, the harness main is compiled into <name> itself, with the same
# definitions and the same force-included header (`-include`, before anything else in every
# translation unit: the way to define a macro such as eigen_assert before any Eigen header).
function(nsforce_add_check name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "FORCE_INCLUDE" "SOURCES;DEFINITIONS")
  if(ARG_DEFINITIONS OR ARG_FORCE_INCLUDE)
    add_executable(${name} ${name}.cpp ${ARG_SOURCES} check_main.cpp)
    target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
    if(ARG_FORCE_INCLUDE)
      target_compile_options(${name} PRIVATE
        "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FORCE_INCLUDE}")
    endif()
  else()
    add_executable(${name} ${name}.cpp ${ARG_SOURCES} $<TARGET_OBJECTS:nsforce_check_main>)
  endif()
  nsforce_check_flags(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "nsforce_check" TIMEOUT 300)
endfunction()

set(NSFORCE_CHECK_OPTIONS_test_instantiation SOURCES instantiate_6_to_8.cpp instantiate_control.cpp)
# The allocation checks: EIGEN_RUNTIME_NO_MALLOC and an eigen_assert that aborts under NDEBUG too,
# in Debug and Release alike, identical in each of its translation units (realtime_eigen_assert.hpp).
set(NSFORCE_CHECK_OPTIONS_test_realtime_alloc FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_realtime_alloc_runtime_joints FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_task_decomposition FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_spatial_robot_alloc FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_spatial_simulation FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_spatial_environment FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_spatial_plant FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_drive_plant FORCE_INCLUDE realtime_eigen_assert.hpp)
set(NSFORCE_CHECK_OPTIONS_test_pose_trajectory FORCE_INCLUDE realtime_eigen_assert.hpp)

file(GLOB NSFORCE_CHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(SORT NSFORCE_CHECK_SOURCES)
foreach(source IN LISTS NSFORCE_CHECK_SOURCES)
  get_filename_component(check_name ${source} NAME_WE)
  nsforce_add_check(${check_name} ${NSFORCE_CHECK_OPTIONS_${check_name}})
endforeach()

# Self-test of the harness: 2 tests pass, 15 fail on purpose; CTest passes it on that exact count.
# tests/python/test_cpp_checks.py inspects its output in detail.
add_executable(check_selftest check_selftest.cpp $<TARGET_OBJECTS:nsforce_check_main>)
nsforce_check_flags(check_selftest)
add_test(NAME check_selftest COMMAND check_selftest)
set_tests_properties(check_selftest PROPERTIES LABELS "harness"
                     PASS_REGULAR_EXPRESSION "(^|\n)2 passed, 15 failed(\r?\n|$)")

# Not a check (no test_ prefix, not registered with CTest): the model terms of SpatialRobot<8> at
# given states, which tests/python/test_cpp_checks.py compares with Pinocchio (the Python binding
# holds at most kMaxRuntimeJoints joints). Input and output formats: the source's first comment.
add_executable(spatial_terms_tool spatial_terms_tool.cpp)
nsforce_check_flags(spatial_terms_tool)
