# The C++ core. Each area lists its own sources explicitly in cpp/src/<area>/sources.cmake
# (appending to PIVOTPLAN_SOURCES) and its tests in cpp/tests/<area>/tests.cmake.
set(PIVOTPLAN_AREAS common model collision planner switching control io sim app)

set(PIVOTPLAN_SOURCES)
set(PIVOTPLAN_RT_SOURCES)   # real-time safe areas (control/), linked by the future app alone
set(PIVOTPLAN_APP_SOURCES)  # pivotplan-rt (app/): links pivotplan_rt only
foreach(area ${PIVOTPLAN_AREAS})
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/sources.cmake)
endforeach()

# Real-time library: control/ (and later io/). Depends on Eigen only; never on planner/ or sim/.
add_library(pivotplan_rt STATIC ${PIVOTPLAN_RT_SOURCES})
target_include_directories(pivotplan_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pivotplan_rt PUBLIC Eigen3::Eigen)
target_compile_options(pivotplan_rt PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(pivotplan_rt PRIVATE PIVOTPLAN_VERSION="${PROJECT_VERSION}")

# pivotplan-rt (app/): the real-time executable. Its library links pivotplan_rt (control, io,
# switching, common) and yaml-cpp, never planner/ or sim/ (the real-time side stays apart: README,
# "Layout").
find_package(yaml-cpp REQUIRED)
add_library(pivotplan_app STATIC ${PIVOTPLAN_APP_SOURCES})
target_include_directories(pivotplan_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/app)
target_link_libraries(pivotplan_app PUBLIC pivotplan_rt Threads::Threads PRIVATE yaml-cpp)
target_compile_options(pivotplan_app PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(pivotplan_app PRIVATE
  PIVOTPLAN_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/python/pivotplan/data")
add_executable(pivotplan-rt apps/pivotplan_rt.cpp)
target_link_libraries(pivotplan-rt PRIVATE pivotplan_app)
set_target_properties(pivotplan-rt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(DEFINED SKBUILD_SCRIPTS_DIR)
  # The wheel's scripts: on PATH in the virtual environment (.venv/bin/pivotplan-rt).
  install(TARGETS pivotplan-rt RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
endif()

# Everything else: model, collision, planner, switching, sim.
add_library(pivotplan_core STATIC ${PIVOTPLAN_SOURCES})
target_include_directories(pivotplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pivotplan_core
  PUBLIC pivotplan_rt Eigen3::Eigen
  PRIVATE pivotplan::orocos-kdl pivotplan::kdl_parser pivotplan::urdfdom_model fcl
          assimp::assimp pivotplan::ipopt proxsuite::proxsuite Threads::Threads
          Qhull::qhull_r pivotplan::tinyxml)
target_compile_options(pivotplan_core PRIVATE -Wall -Wextra)
target_compile_definitions(pivotplan_core PRIVATE PIVOTPLAN_VERSION="${PROJECT_VERSION}")

if(PIVOTPLAN_BUILD_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  if(NOT pybind11_DIR)
    execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
      OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE
    bindings/module.cpp
    bindings/bind_common.cpp
    bindings/bind_model.cpp
    bindings/bind_collision.cpp
    bindings/bind_planner.cpp
    bindings/bind_switching.cpp
    bindings/bind_control.cpp
    bindings/bind_io.cpp
    bindings/bind_sim.cpp)
  target_link_libraries(_core PRIVATE pivotplan_core)
  target_compile_definitions(_core PRIVATE PIVOTPLAN_VERSION="${PROJECT_VERSION}")
  install(TARGETS _core LIBRARY DESTINATION pivotplan)
  if(PIVOTPLAN_DEV_INPLACE)
    add_custom_command(TARGET _core POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:_core> ${PROJECT_SOURCE_DIR}/python/pivotplan/)
  endif()
endif()

if(PIVOTPLAN_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  # pivotplan_add_test(<name> <sources...>): one gtest executable, registered with ctest.
  function(pivotplan_add_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE pivotplan_core GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      PIVOTPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/python/pivotplan/data")
    # A hang fails its test in two minutes (no test takes more than a few seconds).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  endfunction()
  foreach(area ${PIVOTPLAN_AREAS})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/tests.cmake)
      include(${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/tests.cmake)
    endif()
  endforeach()
endif()

option(PIVOTPLAN_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(PIVOTPLAN_BUILD_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)
endif()

if(PIVOTPLAN_BUILD_BENCH)
  # pivotplan_add_bench(<name> <sources...>): a benchmark executable printing JSON.
  function(pivotplan_add_bench name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE pivotplan_core)
    target_compile_definitions(${name} PRIVATE
      PIVOTPLAN_DATA_DIR="${PROJECT_SOURCE_DIR}/python/pivotplan/data")
  endfunction()
  foreach(area ${PIVOTPLAN_AREAS})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/${area}/bench.cmake)
      include(${CMAKE_CURRENT_SOURCE_DIR}/bench/${area}/bench.cmake)
    endif()
  endforeach()
endif()
