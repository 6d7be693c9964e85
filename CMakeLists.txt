cmake_minimum_required(VERSION 3.24)
project(Tessera VERSION 0.1 LANGUAGES C CXX)

# Host build by default: robot code, simulator, apps, tests and benchmarks.
# TESSERA_ROBOT_ONLY builds what the NAO runs (no ODE, OSMesa or OpenCV), for the cross-build.
option(TESSERA_ROBOT_ONLY "Build only the robot code (no simulator, ODE, OSMesa, OpenCV)" OFF)
option(TESSERA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TESSERA_BUILD_BENCHMARKS "Build the Google Benchmark target 'bench'" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely about "literal" + std::string (GCC bug 105651, fixed in 13).
  add_compile_options(-Wno-restrict)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/Make/cmake)
include(PrecompiledHeaders)
include(Sanitizers)

option(TESSERA_HEADER_ONLY_DEPENDENCIES
       "Use Eigen and nlohmann-json straight from the host's headers (cross-builds)" OFF)
if(TESSERA_HEADER_ONLY_DEPENDENCIES)
  # Both are headers only, so a cross-build can use the host's copies. Their config files
  # would put all of /usr/include on the path, whose C library headers are the host's;
  # a folder with just these two libraries keeps the target's own headers in charge.
  set(third_party ${CMAKE_BINARY_DIR}/ThirdPartyHeaders)
  file(MAKE_DIRECTORY ${third_party})
  file(CREATE_LINK /usr/include/eigen3/Eigen ${third_party}/Eigen SYMBOLIC)
  file(CREATE_LINK /usr/include/nlohmann ${third_party}/nlohmann SYMBOLIC)
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${third_party})
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${third_party})
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.11 REQUIRED)
endif()
if(NOT TESSERA_ROBOT_ONLY)
  find_package(PkgConfig REQUIRED)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

# Unity builds: these libraries' sources are compiled up to eight at a time as one file, so
# that the precompiled header is loaded (about 1 s of CPU) and the templates they share are
# instantiated once a batch rather than once a file. Their file-local names do not clash;
# a library joins the list once its sources compile together.
option(TESSERA_UNITY_BUILD "Compile the listed libraries' sources in batches (CMake's UNITY_BUILD)" ON)
set(tessera_unity_libraries TesseraFramework TesseraRepresentations TesseraTools TesseraModulesLib TesseraPlatformLog)

# One library a source folder; its sources are globbed so that adding a file or a
# module folder needs no edit here. A folder without sources becomes an INTERFACE library.
function(tessera_library name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/Src)
    target_link_libraries(${name} PUBLIC ${ARGN})
    tessera_precompiled_headers(${name})
    if(TESSERA_UNITY_BUILD AND name IN_LIST tessera_unity_libraries)
      set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_SOURCE_DIR}/Src)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

tessera_library(TesseraFramework Src/Framework Eigen3::Eigen nlohmann_json::nlohmann_json)
# The code revision the apps print with --version: worked out at every build, compiled in.
set(revision_source ${CMAKE_BINARY_DIR}/Generated/Revision.cpp)
add_custom_target(TesseraRevision
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${revision_source}
                          -P ${CMAKE_SOURCE_DIR}/Make/cmake/Revision.cmake
                  BYPRODUCTS ${revision_source} VERBATIM)
target_sources(TesseraFramework PRIVATE ${revision_source})
# It changes with every commit: compiled alone, so that a new revision recompiles only it.
set_source_files_properties(${revision_source} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(TesseraFramework TesseraRevision)
# The layers, each on the ones below it (Tests/Architecture checks the includes agree):
# Framework < Libs (maths that knows no representation) < Representations < Tools
# (helpers on representations) < Modules; Simulator and Platform use the robot code,
# Evaluation uses all of it, Apps sit on top.
tessera_library(TesseraLibs Src/Libs TesseraFramework)
# sqrt without errno: the same correctly rounded results, but an instruction GCC can make
# SIMD instead of a call it must keep for negative arguments (histogramDistances' loops).
# A precompiled header made without the flag is refused for it (GCC: "not used because
# __NO_MATH_ERRNO__ is defined"), and the compiler then parses the header's whole text
# instead, so the file goes without one: its own includes are less than the header's.
set_source_files_properties(Src/Libs/Colour/HistogramDistance.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                                                                             SKIP_PRECOMPILE_HEADERS ON)
tessera_library(TesseraRepresentations Src/Representations TesseraLibs)
tessera_library(TesseraTools Src/Tools TesseraRepresentations)
tessera_library(TesseraModulesLib Src/Modules TesseraTools)
tessera_library(TesseraPlatformLog Src/Platform/Log TesseraRepresentations)
# Logs compress their images with zstd (Debian's libzstd-dev). The NAO cross-builds have no
# zstd for their target and write images raw (Src/Platform/Log/ImageCompression.h).
if(TESSERA_ROBOT_ONLY)
  set(log_compression_default OFF)
else()
  set(log_compression_default ON)
endif()
option(TESSERA_LOG_COMPRESSION "Compress the images in logs with zstd" ${log_compression_default})
if(TESSERA_LOG_COMPRESSION)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
  target_link_libraries(TesseraPlatformLog PUBLIC PkgConfig::ZSTD)
  target_compile_definitions(TesseraPlatformLog PRIVATE TESSERA_LOG_COMPRESSION)
endif()
# The NAO platform reads LoLA's MessagePack with the log reader's value scanner.
tessera_library(TesseraPlatformNao Src/Platform/Nao TesseraRepresentations TesseraPlatformLog)

# Modules register themselves from static objects in their own source files; nothing
# references those objects, so the archive is linked whole or the linker would drop them.
add_library(TesseraModules INTERFACE)
get_target_property(modules_type TesseraModulesLib TYPE)
if(modules_type STREQUAL "STATIC_LIBRARY")
  target_link_libraries(TesseraModules INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,TesseraModulesLib>")
else()
  target_link_libraries(TesseraModules INTERFACE TesseraModulesLib)
endif()

if(NOT TESSERA_ROBOT_ONLY)
  tessera_library(TesseraSimulator Src/Simulator TesseraTools
                  PkgConfig::ODE PkgConfig::OSMESA opencv_core opencv_imgproc opencv_imgcodecs)
  tessera_library(TesseraPlatformSim Src/Platform/Sim TesseraSimulator)
  # Camera images and their table into logs (logimport), with OpenCV's JPEG and PNG.
  tessera_library(TesseraPlatformImport Src/Platform/Import TesseraPlatformNao TesseraPlatformLog
                  opencv_core opencv_imgproc opencv_imgcodecs)
  # Matches run every robot's module graph, so evaluation is where the modules are linked.
  tessera_library(TesseraEvaluation Src/Evaluation TesseraPlatformSim TesseraPlatformLog TesseraPlatformImport
                  TesseraModules)
  include(ViewerAssets) # report.html's page and plotting library, built into TesseraEvaluation
endif()

add_subdirectory(Src/Apps)

if(TESSERA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Tests)
endif()
