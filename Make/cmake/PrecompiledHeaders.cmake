# Precompiled headers: nlohmann-json and Eigen take two to three seconds to parse in every
# translation unit, more than most of our sources cost to compile. One precompiled header
# for the robot code and apps (made for TesseraFramework) and one for the tests (gtest on
# top) are reused by every other target, so each is parsed once a build.
# ccache cannot cache translation units that use a precompiled header, so with ccache as
# the compiler launcher they are off (a warm ccache is faster still).
option(TESSERA_PRECOMPILED_HEADERS "Precompile nlohmann-json, Eigen and the standard headers" ON)
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(TESSERA_PRECOMPILED_HEADERS OFF)
endif()

set(tessera_precompiled_headers
    <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
    <span> <sstream> <stdexcept> <string> <vector> <Eigen/Core> <Eigen/Geometry>
    <nlohmann/json.hpp>)

# tessera_precompiled_headers(TARGET): the robot code's precompiled header, made by
# TesseraFramework and reused.
function(tessera_precompiled_headers target)
  if(NOT TESSERA_PRECOMPILED_HEADERS)
    return()
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  if(target STREQUAL "TesseraFramework")
    target_precompile_headers(${target} PRIVATE ${tessera_precompiled_headers})
  else()
    target_precompile_headers(${target} REUSE_FROM TesseraFramework)
  endif()
endfunction()

# tessera_test_precompiled_headers(TARGET ANCHOR): the tests' precompiled header, made by
# ANCHOR (the first test executable) and reused by the others.
function(tessera_test_precompiled_headers target anchor)
  if(NOT TESSERA_PRECOMPILED_HEADERS)
    return()
  endif()
  if(target STREQUAL anchor)
    target_precompile_headers(${target} PRIVATE ${tessera_precompiled_headers} <gtest/gtest.h>
                              <gmock/gmock.h>)
  else()
    target_precompile_headers(${target} REUSE_FROM ${anchor})
  endif()
endfunction()
