# A C++ user of an installed nsforce: find_package(nsforce) + nsforce::nsforce, nothing else (the
# C++17 requirement, the include directory and Eigen come from the exported target).
# Built and run by tests/python/test_cpp_checks.py against a `cmake --install` prefix.
cmake_minimum_required(VERSION 3.20)
project(nsforce_consumer LANGUAGES CXX)

find_package(nsforce 0.1 REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app PRIVATE nsforce::nsforce)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(app PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()
