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
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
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
  tessera_test(Platform/Sim TesseraPlatformSim TesseraModules)
  tessera_test(Evaluation TesseraEvaluation)
  # The match viewer in headless Chromium: a short simmatch run's report.html; the screenshot is
  # Testing/Viewer/screenshot.png of the build folder. Skipped (77) only where there is no Chromium.
  add_test(NAME Viewer.Browser
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Evaluation/Viewer/browserTest.sh $<TARGET_FILE:simmatch>
                   ${CMAKE_BINARY_DIR}/Testing/Viewer ${TESSERA_VENDOR_DIR}/node_modules
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Viewer.Browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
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
endif()

# Regression: each log in Tests/Regression/Logs is replayed through the module graph and
# its compass outputs compared with the stored expectations (Util/recordRegressionLogs.sh).
file(GLOB regression_logs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Regression/Logs/*.log)
foreach(log IN LISTS regression_logs)
  get_filename_component(name ${log} NAME_WE)
  add_test(NAME Regression.${name}
           COMMAND replay ${log} --expect ${CMAKE_CURRENT_SOURCE_DIR}/Regression/Logs/${name}.expected.json
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
