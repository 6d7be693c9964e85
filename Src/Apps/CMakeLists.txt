# One folder an app; each is listed here with what it links.
function(tessera_app name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN})
  tessera_precompiled_headers(${name})
endfunction()

tessera_app(tessera-graph TesseraModules)
tessera_app(replay TesseraPlatformLog TesseraModules)
# The robot's program: the cycle on the NAO, or replaying a log.
tessera_app(tessera TesseraPlatformNao TesseraPlatformLog TesseraModules)

if(NOT TESSERA_ROBOT_ONLY)
  # Apps that need OpenCV, ODE or OSMesa.
  tessera_app(logtool TesseraPlatformLog opencv_imgcodecs)
  tessera_app(logimport TesseraPlatformImport)
  tessera_app(simshot TesseraEvaluation)
  tessera_app(simmatch TesseraEvaluation)
  tessera_app(simsweep TesseraEvaluation)
  tessera_app(simrecord TesseraPlatformSim TesseraPlatformLog TesseraModules)
  tessera_app(tiledebug TesseraEvaluation)
  tessera_app(perceptiondebug TesseraEvaluation opencv_imgcodecs)
  tessera_app(compasseval TesseraEvaluation)
  tessera_app(cameracalibrate TesseraEvaluation)
  tessera_app(suitereport TesseraEvaluation)
endif()
