include(GoogleTest)

# One test executable a folder under Tests/ (mirroring Src/); its *.cpp are globbed.
# The executable is named after the folder: Tests/Platform/Log -> testPlatformLog.
function(tessera_test folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "" name "test${folder}")
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock ${ARGN})
  target_compile_definitions(${name} PRIVATE
    TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TESSERA_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(ARGN MATCHES "Tessera") # the precompiled header needs the framework's include paths
    tessera_test_precompiled_headers(${name} testFramework)
  endif()
  # Each test is labelled with its suite (ctest -L testModules), so that a run can pick suites.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

tessera_test(Architecture)
tessera_test(Framework TesseraFramework)
tessera_test(Libs TesseraLibs)
tessera_test(Tools TesseraTools)
tessera_test(Modules TesseraModules)
tessera_test(Platform/Log TesseraPlatformLog TesseraModules)
tessera_test(Platform/Nao TesseraPlatformNao TesseraModules)
if(NOT TESSERA_ROBOT_ONLY)
  tessera_test(Simulator TesseraSimulator)
  tessera_test(Platform/Sim TesseraEvaluation)
  tessera_test(Platform/Import TesseraPlatformImport TesseraModules)
  tessera_test(Evaluation TesseraEvaluation)
  # The match viewer in headless Chromium: a short simmatch run's report.html; the screenshot is
  # Testing/Viewer/screenshot.png of the build folder. Skipped (77) only where there is no Chromium.
  add_test(NAME Viewer.Browser
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Evaluation/Viewer/browserTest.sh $<TARGET_FILE:simmatch>
                   ${CMAKE_BINARY_DIR}/Testing/Viewer ${TESSERA_VENDOR_DIR}/node_modules
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Viewer.Browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # A real single-node Slurm (installed when missing): a 4-task sweep as a job array and its merge
  # (Tests/Evaluation/Slurm). Label "slurm": ctest -L slurm runs it alone, -LE slurm leaves it out.
  add_test(NAME Slurm.SingleNodeSweep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Evaluation/Slurm/slurmTest.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/Testing/Slurm
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Slurm.SingleNodeSweep PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# The apps' command-line convention, checked on the built executables.
set(apps tessera tessera-graph replay)
if(NOT TESSERA_ROBOT_ONLY)
  list(APPEND apps logtool logimport simshot simmatch simsweep simrecord tiledebug perceptiondebug compasseval cameracalibrate suitereport)
endif()
tessera_test(Apps nlohmann_json::nlohmann_json)
list(JOIN apps "," app_list)
target_compile_definitions(testApps PRIVATE TESSERA_APPS="${app_list}")
add_dependencies(testApps ${apps})
if(NOT TESSERA_ROBOT_ONLY)
  target_compile_definitions(testApps PRIVATE TESSERA_WITH_SIMULATOR)
  target_link_libraries(testApps PRIVATE opencv_imgcodecs)
endif()

# MCAP files of logtool and simmatch read back by an independent reader (@mcap/core on node;
# skipped where Util/installMcapReader.sh has not installed it).
if(NOT TESSERA_ROBOT_ONLY)
  add_test(NAME Apps.McapRoundTrip
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Apps/Mcap/mcapRoundTrip.sh $<TARGET_FILE_DIR:logtool>
                   ${CMAKE_BINARY_DIR}/McapRoundTrip
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Apps.McapRoundTrip PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Tests/Benchmarks/*.cpp -> bench (not part of ctest). Benchmarks compare with OpenCV and
# measure the simulator, so a robot-only build has none.
if(TESSERA_BUILD_BENCHMARKS AND NOT TESSERA_ROBOT_ONLY)
  find_package(benchmark REQUIRED)
  file(GLOB_RECURSE bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/*.cpp)
  add_executable(bench ${bench_sources})
  target_link_libraries(bench PRIVATE benchmark::benchmark benchmark::benchmark_main
                        TesseraModules TesseraEvaluation opencv_imgproc)
  target_compile_definitions(bench PRIVATE TESSERA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  tessera_precompiled_headers(bench)
endif()

# Regression: each log in Tests/Regression/Logs is replayed through the compass modules with
# the logged pose (the Replay scenario) and their outputs compared with the stored
# expectations (Util/recordRegressionLogs.sh).
file(GLOB regression_logs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Regression/Logs/*.log)
foreach(log IN LISTS regression_logs)
  get_filename_component(name ${log} NAME_WE)
  add_test(NAME Regression.${name}
           COMMAND replay ${log} --scenario Replay
                   --expect ${CMAKE_CURRENT_SOURCE_DIR}/Regression/Logs/${name}.expected.json
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The same log cut into the current format (images compressed): the replay must be the same.
  if(NOT TESSERA_ROBOT_ONLY)
    add_test(NAME Regression.${name}.compressed
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Regression/replayCompressed.sh $<TARGET_FILE:logtool>
                     $<TARGET_FILE:replay> ${log} ${CMAKE_CURRENT_SOURCE_DIR}/Regression/Logs/${name}.expected.json
                     ${CMAKE_BINARY_DIR}/Testing/Regression/${name}.log
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
endforeach()

# The soak's short version (Make/soak.sh: 5 simulated minutes of Hall2024, 5 a team, ambiguity
# events, every blackboard checked for NaN each frame, memory sampled). Long on a loaded machine:
# `ctest -L soak` runs it alone, `ctest -LE soak` everything else. Ten robots play at about
# half real time on 2 idle cores, so it is registered only with -DTESSERA_SOAK_TEST=ON.
option(TESSERA_SOAK_TEST "Register the 5-minute soak (Soak.FiveMinutes) with CTest" OFF)
if(TESSERA_SOAK_TEST AND NOT TESSERA_ROBOT_ONLY)
  add_test(NAME Soak.FiveMinutes COMMAND ${CMAKE_SOURCE_DIR}/Make/soak.sh 5 ${CMAKE_BINARY_DIR}/Testing/Soak 5
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Soak.FiveMinutes PROPERTIES LABELS soak TIMEOUT 5400
                       ENVIRONMENT "TESSERA_BUILD=${CMAKE_BINARY_DIR}")
endif()
