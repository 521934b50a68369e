# pivotplan: one CMake project for the plain C++ build (ctest) and the Python wheel
# (scikit-build-core sets SKBUILD and turns PIVOTPLAN_BUILD_PYTHON on through pyproject.toml).
cmake_minimum_required(VERSION 3.22)
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(_pp_version ${SKBUILD_PROJECT_VERSION})
else()
  # The version lives in pyproject.toml only; read it from there for plain CMake builds.
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _pp_toml)
  string(REGEX MATCH "\nversion = \"([0-9.]+)\"" _m "${_pp_toml}")
  set(_pp_version ${CMAKE_MATCH_1})
endif()
project(pivotplan VERSION ${_pp_version} LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PIVOTPLAN_BUILD_PYTHON "Build the pivotplan._core Python extension" OFF)
option(PIVOTPLAN_BUILD_TESTS "Build the C++ tests (ctest)" ON)
option(PIVOTPLAN_BUILD_BENCH "Build the C++ benchmark executables" ON)
option(PIVOTPLAN_DEV_INPLACE "Copy the extension into python/pivotplan for PYTHONPATH=python" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PivotplanDeps)

if(PIVOTPLAN_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(cpp)
