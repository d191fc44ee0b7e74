# nsforce C++ benchmarks (issue 5), added by the top level with -DNSFORCE_BUILD_BENCHMARKS=ON:
#
#   nsforce_bench        nsforce only (always built): the planar arm and the Franka Panda.
#   nsforce_bench_peers  nsforce and its peers in one run, with -DNSFORCE_BENCH_PINOCCHIO=ON (the
#                        `pin` wheel's headers, used header-only) and/or -DNSFORCE_BENCH_MUJOCO=ON
#                        (the `mujoco` wheel's libmujoco), both found in the Python environment of
#                        Python_EXECUTABLE, as the top level finds cmeel-eigen.
#   bench_run            runs the more complete of the two, pinned with `taskset -c
#                        ${NSFORCE_BENCH_CPU}`, writing ${CMAKE_BINARY_DIR}/bench_results.json.
#   bench_callgrind      (valgrind found) a callgrind profile of Controller<4>::step.
#
# Every benchmark translation unit, ours and the peers', gets the same flags: the build type's,
# then NSFORCE_BENCH_OPT_FLAGS (default -O3), -g (no effect on the generated code; callgrind's line
# information), NDEBUG (Pinocchio's and Eigen's asserts off), and -march=native with NSFORCE_NATIVE
# (Pinocchio is used header-only, so it gets it too; libmujoco.so is a prebuilt binary). The flags
# are written into the JSON. Compiling against Pinocchio takes minutes: nothing here is built by the
# tests (tests/python/test_cpp_checks.py) or by pip, and the peers are off by default.

option(NSFORCE_BENCH_PINOCCHIO "Benchmark against Pinocchio (headers of the pin wheel)" OFF)
option(NSFORCE_BENCH_MUJOCO "Benchmark against MuJoCo (libmujoco of the mujoco wheel)" OFF)
set(NSFORCE_BENCH_OPT_FLAGS "-O3" CACHE STRING
    "Optimisation flags of every benchmark translation unit (nsforce and peers alike)")
set(NSFORCE_BENCH_CPU "1" CACHE STRING "CPU bench_run pins the benchmark to (empty: no pinning)")
set(NSFORCE_BENCH_ARGS "" CACHE STRING "Extra arguments of bench_run, e.g. --repetitions 9")

# ---- Flags, stated in the output ------------------------------------------------------------------
separate_arguments(NSFORCE_BENCH_OPT_LIST UNIX_COMMAND "${NSFORCE_BENCH_OPT_FLAGS}")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _nsforce_bench_config)
set(_nsforce_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_nsforce_bench_config}}")
string(APPEND _nsforce_bench_flags " -std=c++17 ${NSFORCE_BENCH_OPT_FLAGS} -g -DNDEBUG")
if(NSFORCE_NATIVE)
  string(APPEND _nsforce_bench_flags " -march=native")
  set(NSFORCE_BENCH_NATIVE_VALUE 1)
else()
  set(NSFORCE_BENCH_NATIVE_VALUE 0)
endif()
string(APPEND _nsforce_bench_flags " -Wall -Wextra -Wpedantic -Werror")
# GCC before 13 warns "'__Y' is used uninitialized" / "may be used uninitialized" inside its own
# AVX-512 intrinsic headers (the self-initialised `__m256d __Y = __Y;` of _mm256_undefined_pd,
# reached through Eigen's AVX-512 packet code with -march=native on an AVX-512 CPU; GCC bug
# 105593): false positives in system headers that -Werror turns into errors. These two warnings
# are off for such native GCC builds only; the portable build keeps them.
set(NSFORCE_BENCH_EXTRA_WARNING_FLAGS "")
if(NSFORCE_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(NSFORCE_BENCH_EXTRA_WARNING_FLAGS -Wno-uninitialized -Wno-maybe-uninitialized)
  string(APPEND _nsforce_bench_flags " -Wno-uninitialized -Wno-maybe-uninitialized")
endif()
string(REGEX REPLACE "  +" " " _nsforce_bench_flags "${_nsforce_bench_flags}")
string(STRIP "${_nsforce_bench_flags}" NSFORCE_BENCH_FLAGS_TEXT)
if(CMAKE_BUILD_TYPE)
  set(NSFORCE_BENCH_BUILD_TYPE_TEXT "${CMAKE_BUILD_TYPE}")
else()
  set(NSFORCE_BENCH_BUILD_TYPE_TEXT "(none)")
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cpp/build_info.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/nsforce_bench_build_info.hpp @ONLY)

function(nsforce_bench_target target)
  target_link_libraries(${target} PRIVATE nsforce::nsforce)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp
                                               ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_options(${target} PRIVATE ${NSFORCE_BENCH_OPT_LIST} -g)
  target_compile_definitions(${target} PRIVATE NDEBUG)
  nsforce_strict_warnings(${target})  # -Wall -Wextra -Wpedantic -Werror (+ -march=native)
  target_compile_options(${target} PRIVATE ${NSFORCE_BENCH_EXTRA_WARNING_FLAGS})
endfunction()

add_executable(nsforce_bench cpp/bench_nsforce.cpp)
nsforce_bench_target(nsforce_bench)

# ---- Peers from the Python environment ------------------------------------------------------------
set(NSFORCE_BENCH_PEER_SOURCES "")
set(NSFORCE_BENCH_PEER_DEFINITIONS "")
set(NSFORCE_BENCH_PEER_LIBRARIES "")
if(NSFORCE_BENCH_PINOCCHIO OR NSFORCE_BENCH_MUJOCO)
  if(NOT Python_EXECUTABLE)
    find_package(Python COMPONENTS Interpreter REQUIRED)
  endif()
endif()

if(NSFORCE_BENCH_PINOCCHIO)
  # The pin wheel installs Pinocchio, Boost and Eigen under <site-packages>/cmeel.prefix.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
    OUTPUT_VARIABLE _nsforce_bench_cmeel OUTPUT_STRIP_TRAILING_WHITESPACE)
  # find_package(pinocchio) is not used: its config requires every dependency of the compiled
  # libraries (urdfdom_headers, coal, OpenMP, ...), which the wheels do not all provide. The header
  # target's include directory and definitions are taken from its exported pinocchioTargets.cmake
  # instead (the Boost.MPL/Fusion limits: BOOST_MPL_LIMIT_LIST_SIZE=30,
  # BOOST_MPL_LIMIT_VECTOR_SIZE=30, BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS,
  # BOOST_FUSION_INVOKE_MAX_ARITY=12); no libpinocchio is linked.
  find_path(NSFORCE_BENCH_PINOCCHIO_INCLUDE_DIR pinocchio/multibody.hpp
            HINTS ${_nsforce_bench_cmeel} PATH_SUFFIXES include NO_DEFAULT_PATH REQUIRED)
  find_file(NSFORCE_BENCH_PINOCCHIO_TARGETS pinocchioTargets.cmake
            HINTS ${_nsforce_bench_cmeel} PATH_SUFFIXES lib/cmake/pinocchio lib64/cmake/pinocchio
            NO_DEFAULT_PATH)
  set(_nsforce_bench_pinocchio_definitions
      BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30
      BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS BOOST_FUSION_INVOKE_MAX_ARITY=12)
  if(NSFORCE_BENCH_PINOCCHIO_TARGETS)
    file(READ ${NSFORCE_BENCH_PINOCCHIO_TARGETS} _nsforce_bench_targets)
    string(REGEX MATCH
           "set_target_properties\\(pinocchio::pinocchio_headers PROPERTIES[ \t\r\n]*INTERFACE_COMPILE_DEFINITIONS \"([^\"]*)\""
           _nsforce_bench_match "${_nsforce_bench_targets}")
    if(CMAKE_MATCH_1)
      set(_nsforce_bench_pinocchio_definitions ${CMAKE_MATCH_1})
    endif()
  endif()
  file(STRINGS ${NSFORCE_BENCH_PINOCCHIO_INCLUDE_DIR}/pinocchio/config.hpp _nsforce_bench_version
       REGEX "define PINOCCHIO_VERSION \"")
  string(REGEX REPLACE ".*PINOCCHIO_VERSION \"([^\"]*)\".*" "\\1" _nsforce_bench_version
         "${_nsforce_bench_version}")
  add_library(nsforce_bench_pinocchio_headers INTERFACE)
  target_include_directories(nsforce_bench_pinocchio_headers SYSTEM INTERFACE
                             ${NSFORCE_BENCH_PINOCCHIO_INCLUDE_DIR})
  target_compile_definitions(nsforce_bench_pinocchio_headers INTERFACE
                             ${_nsforce_bench_pinocchio_definitions})
  target_link_libraries(nsforce_bench_pinocchio_headers INTERFACE Eigen3::Eigen)
  set(_nsforce_bench_pinocchio nsforce_bench_pinocchio_headers)
  message(STATUS "nsforce bench: Pinocchio headers in ${NSFORCE_BENCH_PINOCCHIO_INCLUDE_DIR} "
                 "(version ${_nsforce_bench_version}); definitions ${_nsforce_bench_pinocchio_definitions}")
  list(APPEND NSFORCE_BENCH_PEER_SOURCES cpp/bench_pinocchio.cpp cpp/bench_pinocchio_panda.cpp)
  if(NSFORCE_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # Same GCC < 13 family of false positives, in Pinocchio's joint code under AVX-512: Eigen's
    # 64-byte packet paths of dynamic-size blocks, unreachable for 6-vectors, trip -Warray-bounds
    # and -Wstringop-overread. Off for this one translation unit (warnings only, no codegen change).
    set_source_files_properties(cpp/bench_pinocchio.cpp cpp/bench_pinocchio_panda.cpp PROPERTIES
      COMPILE_OPTIONS "-Wno-array-bounds;-Wno-stringop-overread")
    string(APPEND NSFORCE_BENCH_FLAGS_TEXT
           "; bench_pinocchio*.cpp also -Wno-array-bounds -Wno-stringop-overread")
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cpp/build_info.hpp.in
                   ${CMAKE_CURRENT_BINARY_DIR}/nsforce_bench_build_info.hpp @ONLY)
  endif()
  list(APPEND NSFORCE_BENCH_PEER_DEFINITIONS NSFORCE_BENCH_WITH_PINOCCHIO)
  list(APPEND NSFORCE_BENCH_PEER_LIBRARIES ${_nsforce_bench_pinocchio})
endif()

if(NSFORCE_BENCH_MUJOCO)
  # The mujoco wheel ships libmujoco.so.<version> and include/mujoco/*.h inside its package.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import importlib.util; s = importlib.util.find_spec('mujoco'); print(s.submodule_search_locations[0] if s else '')"
    OUTPUT_VARIABLE _nsforce_bench_mujoco_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _nsforce_bench_mujoco_dir)
    message(FATAL_ERROR "NSFORCE_BENCH_MUJOCO: no mujoco package for ${Python_EXECUTABLE}")
  endif()
  find_path(NSFORCE_BENCH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h
            HINTS ${_nsforce_bench_mujoco_dir}/include NO_DEFAULT_PATH REQUIRED)
  file(GLOB _nsforce_bench_mujoco_libs ${_nsforce_bench_mujoco_dir}/libmujoco.so*)
  list(SORT _nsforce_bench_mujoco_libs)
  list(LENGTH _nsforce_bench_mujoco_libs _nsforce_bench_mujoco_count)
  if(_nsforce_bench_mujoco_count EQUAL 0)
    message(FATAL_ERROR "NSFORCE_BENCH_MUJOCO: no libmujoco.so* in ${_nsforce_bench_mujoco_dir}")
  endif()
  list(GET _nsforce_bench_mujoco_libs 0 NSFORCE_BENCH_MUJOCO_LIBRARY)
  add_library(nsforce_bench_mujoco SHARED IMPORTED)
  set_target_properties(nsforce_bench_mujoco PROPERTIES
    IMPORTED_LOCATION ${NSFORCE_BENCH_MUJOCO_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${NSFORCE_BENCH_MUJOCO_INCLUDE_DIR})
  message(STATUS "nsforce bench: MuJoCo ${NSFORCE_BENCH_MUJOCO_LIBRARY}")
  list(APPEND NSFORCE_BENCH_PEER_SOURCES cpp/bench_mujoco.cpp)
  list(APPEND NSFORCE_BENCH_PEER_DEFINITIONS NSFORCE_BENCH_WITH_MUJOCO)
  list(APPEND NSFORCE_BENCH_PEER_LIBRARIES nsforce_bench_mujoco)
endif()

set(NSFORCE_BENCH_RUN_TARGET nsforce_bench)
if(NSFORCE_BENCH_PEER_SOURCES)
  add_executable(nsforce_bench_peers cpp/bench_nsforce.cpp ${NSFORCE_BENCH_PEER_SOURCES})
  nsforce_bench_target(nsforce_bench_peers)
  target_compile_definitions(nsforce_bench_peers PRIVATE ${NSFORCE_BENCH_PEER_DEFINITIONS})
  target_link_libraries(nsforce_bench_peers PRIVATE ${NSFORCE_BENCH_PEER_LIBRARIES})
  set(NSFORCE_BENCH_RUN_TARGET nsforce_bench_peers)
endif()

# ---- Running -------------------------------------------------------------------------------------
separate_arguments(_nsforce_bench_args UNIX_COMMAND "${NSFORCE_BENCH_ARGS}")
set(_nsforce_bench_pin "")
find_program(NSFORCE_TASKSET taskset)
if(NSFORCE_TASKSET AND NOT NSFORCE_BENCH_CPU STREQUAL "")
  set(_nsforce_bench_pin ${NSFORCE_TASKSET} -c ${NSFORCE_BENCH_CPU})
endif()
add_custom_target(bench_run
  COMMAND ${_nsforce_bench_pin} $<TARGET_FILE:${NSFORCE_BENCH_RUN_TARGET}>
          --json ${CMAKE_BINARY_DIR}/bench_results.json ${_nsforce_bench_args}
  DEPENDS ${NSFORCE_BENCH_RUN_TARGET}
  USES_TERMINAL
  COMMENT "Running ${NSFORCE_BENCH_RUN_TARGET} -> ${CMAKE_BINARY_DIR}/bench_results.json")

find_program(NSFORCE_VALGRIND valgrind)
find_program(NSFORCE_CALLGRIND_ANNOTATE callgrind_annotate)
if(NSFORCE_VALGRIND AND NSFORCE_CALLGRIND_ANNOTATE)
  set(_nsforce_callgrind_out ${CMAKE_BINARY_DIR}/callgrind.controller.out)
  add_custom_target(bench_callgrind
    COMMAND ${NSFORCE_VALGRIND} --tool=callgrind --callgrind-out-file=${_nsforce_callgrind_out}
            --collect-atstart=no --toggle-collect=nsforce_bench_profile_region
            --dump-instr=yes $<TARGET_FILE:nsforce_bench>
            --profile controller/full_step/nsforce --calls 10000
    COMMAND ${NSFORCE_CALLGRIND_ANNOTATE} --inclusive=no ${_nsforce_callgrind_out}
            > ${CMAKE_BINARY_DIR}/callgrind.controller.txt
    COMMAND ${NSFORCE_CALLGRIND_ANNOTATE} --inclusive=yes ${_nsforce_callgrind_out}
            > ${CMAKE_BINARY_DIR}/callgrind.controller.inclusive.txt
    DEPENDS nsforce_bench
    USES_TERMINAL
    COMMENT "callgrind of Controller<4>::step (10,000 calls; instructions per step = total / 10,000) -> ${CMAKE_BINARY_DIR}/callgrind.controller*.txt")
endif()
