cmake_minimum_required(VERSION 3.22)
project(Arco VERSION 0.1.0 LANGUAGES CXX)

# Release is the default: the physics is only meaningful at speed, and the tests render real notes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tuning for the build machine is on by default because CI builds and runs on the same machine.
# No fast-math anywhere: the contact solve relies on IEEE semantics (NaN checks, exact branch tests).
option(ARCO_NATIVE "Tune for the build machine (-march=native)" ON)
option(ARCO_BUILD_TESTS "Build the Catch2 test suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(ARCO_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native ARCO_HAS_MARCH_NATIVE)
  if(ARCO_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(Source)
add_subdirectory(Standalone)

if(ARCO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(Tests)
endif()
