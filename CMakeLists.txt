cmake_minimum_required(VERSION 3.20)
project(nsforce VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Force and impedance control of redundant robots in unstructured environments")

# Top level (our own build, pip's, or the C++ checks) or a subproject of someone else's build
# (add_subdirectory, FetchContent)? PROJECT_IS_TOP_LEVEL exists from CMake 3.21; before, compare
# the directories. As a subproject, nsforce only adds the nsforce::nsforce target: no tests, no
# benchmarks, no -Werror on anything, and no install rules unless NSFORCE_INSTALL asks for them.
if(DEFINED PROJECT_IS_TOP_LEVEL)
  set(NSFORCE_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
elseif(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(NSFORCE_IS_TOP_LEVEL ON)
else()
  set(NSFORCE_IS_TOP_LEVEL OFF)
endif()

if(NSFORCE_IS_TOP_LEVEL)
  # A parent project chooses its own standard and its own compile database.
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(CMakeDependentOption)

if(SKBUILD AND NSFORCE_IS_TOP_LEVEL)  # pip building nsforce itself (scikit-build-core)
  set(NSFORCE_IN_PIP ON)
else()
  set(NSFORCE_IN_PIP OFF)
endif()
option(NSFORCE_BUILD_PYTHON "Build the pybind11 extension nsforce._core" ${NSFORCE_IN_PIP})
# Forced OFF in a subproject: the checks and benchmarks are this repository's, not a user's.
cmake_dependent_option(NSFORCE_BUILD_TESTS "Build the C++ check suite under tests/cpp" OFF
                       "NSFORCE_IS_TOP_LEVEL" OFF)
cmake_dependent_option(NSFORCE_BUILD_BENCHMARKS "Build the C++ benchmarks under bench/" OFF
                       "NSFORCE_IS_TOP_LEVEL" OFF)
option(NSFORCE_NATIVE "Compile our targets with -march=native (not portable; off for wheels)" OFF)
# Install rules and the CMake package (find_package(nsforce)): on for a top-level build outside
# pip, off in a subproject unless the parent sets it (to install nsforce along with itself).
if(NSFORCE_IS_TOP_LEVEL AND NOT NSFORCE_IN_PIP)
  set(NSFORCE_INSTALL_DEFAULT ON)
else()
  set(NSFORCE_INSTALL_DEFAULT OFF)
endif()
option(NSFORCE_INSTALL "Install the headers and export nsforce::nsforce" ${NSFORCE_INSTALL_DEFAULT})

# --- Eigen 3.4: a user's own installation first, else the cmeel-eigen wheel's. -------------------
# pip builds in an isolated environment whose cmeel-eigen keeps Eigen3Config.cmake under
# <site-packages>/cmeel.prefix, where find_package does not look: ask the build's Python for every
# such prefix on its path (docs/developing.md).
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  if(NOT Python_EXECUTABLE)
    find_package(Python COMPONENTS Interpreter QUIET)
  endif()
  if(Python_EXECUTABLE)
    # Every importable location that holds a cmeel.prefix (pip's isolated build env included).
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c
              "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
      OUTPUT_VARIABLE NSFORCE_CMEEL_PREFIXES
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND CMAKE_PREFIX_PATH ${NSFORCE_CMEEL_PREFIXES})
  endif()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()
message(STATUS "nsforce: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

# --- The header-only library. -------------------------------------------------------------------
add_library(nsforce INTERFACE)
add_library(nsforce::nsforce ALIAS nsforce)
target_include_directories(nsforce INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)  # simulate_batch()'s thread pool (batch.hpp)
target_link_libraries(nsforce INTERFACE Eigen3::Eigen Threads::Threads)
target_compile_features(nsforce INTERFACE cxx_std_17)

# Warnings and optional native code generation for the targets we build ourselves; warnings are
# errors only in our own (top-level) builds, never in a parent project's.
function(nsforce_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC's -Wmaybe-uninitialized reports reads of the bounded storage of kRuntimeJoints vectors
  # beyond their run-time size (Eigen's reductions at -O3): reads that never happen. The checks'
  # NaN-initialised Debug build is what finds uninitialised reads (docs/developing.md).
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  if(NSFORCE_IS_TOP_LEVEL)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(NSFORCE_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()

# --- Python extension (built by scikit-build-core). -----------------------------------------------
if(NSFORCE_BUILD_PYTHON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB NSFORCE_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  # Build time (docs/developing.md#build-time). instances_*.cpp compile the nsforce templates the
  # extension calls, once, for the runtime joint count, at -O3 and without pybind11, each from the
  # headers its list needs; the binding sources see them as extern templates (bindings.hpp) and
  # hold only the glue (argument conversion, classes, docstrings), built at -Og as one unity
  # source: pybind11's headers cost each source 9 to 13 s, so a split glue takes more CPU, and -Og
  # takes 14 % less time than -O1 for the same per-call speed. The three instance sources and the
  # glue build in parallel (no job pool: with the general controller's instances the instance
  # sources, one after the other, took longer than the glue).
  # Longest first: a -j2 build starts them in this order, beside the glue (pip's Ninja runs all
  # four at once). The glue is every other binding source.
  set(NSFORCE_INSTANCE_SOURCES
      ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/instances_task.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/instances_model.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/instances_control.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/instances_spatial.cpp)
  set(NSFORCE_GLUE_SOURCES ${NSFORCE_BINDING_SOURCES})
  list(REMOVE_ITEM NSFORCE_GLUE_SOURCES ${NSFORCE_INSTANCE_SOURCES})
  add_library(nsforce_bindings_glue OBJECT ${NSFORCE_GLUE_SOURCES})
  set_target_properties(nsforce_bindings_glue PROPERTIES
    UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0 POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(nsforce_bindings_glue PRIVATE pybind11::module nsforce::nsforce)
  target_compile_options(nsforce_bindings_glue PRIVATE $<$<NOT:$<CONFIG:Debug>>:-Og>)
  target_compile_definitions(nsforce_bindings_glue PRIVATE NSFORCE_VERSION="${PROJECT_VERSION}")
  nsforce_strict_warnings(nsforce_bindings_glue)
  # NO_EXTRAS: no LTO (it doubles the build time of these template-heavy sources for no gain).
  pybind11_add_module(_core NO_EXTRAS ${NSFORCE_INSTANCE_SOURCES})
  target_link_libraries(_core PRIVATE nsforce_bindings_glue nsforce::nsforce)
  nsforce_strict_warnings(_core)
  install(TARGETS _core LIBRARY DESTINATION nsforce)
endif()

# --- C++ checks and benchmarks. -------------------------------------------------------------------
if(NSFORCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  add_subdirectory(examples)  # built (strict warnings) and run by the tests: they are documentation
endif()
if(NSFORCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# --- Install and export for C++ users: find_package(nsforce) + nsforce::nsforce. ------------------
if(NSFORCE_INSTALL)
  install(TARGETS nsforce EXPORT nsforceTargets)
  install(DIRECTORY cpp/include/nsforce DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(NSFORCE_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/nsforce/cmake)
  install(EXPORT nsforceTargets NAMESPACE nsforce:: DESTINATION ${NSFORCE_CMAKE_DIR})
  # Where this configuration found Eigen: the installed config looks there when a consumer's own
  # search (CMAKE_PREFIX_PATH, the system) finds none, e.g. the cmeel-eigen wheel of the Python
  # that configured nsforce.
  set(NSFORCE_EIGEN3_DIR "${Eigen3_DIR}")
  configure_package_config_file(cmake/nsforceConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/nsforceConfig.cmake INSTALL_DESTINATION ${NSFORCE_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nsforceConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nsforceConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/nsforceConfigVersion.cmake
          DESTINATION ${NSFORCE_CMAKE_DIR})
endif()
