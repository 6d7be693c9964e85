# The match viewer (report.html) built into TesseraEvaluation: its page, style and scripts
# (Src/Evaluation/Viewer) and uPlot, the plotting library, from the npm package that
# Util/fetchViewerPackages.sh installs into Build/Vendor (run here if it is missing). The
# files become a generated source (Make/cmake/EmbedText.cmake), rebuilt when one changes,
# so the programs need no file of the source tree at run time.
set(TESSERA_VENDOR_DIR "${CMAKE_SOURCE_DIR}/Build/Vendor" CACHE PATH
    "Where set-up installs the npm packages the viewer and its browser test use")
set(uplot "${TESSERA_VENDOR_DIR}/node_modules/uplot/dist")
if(NOT EXISTS "${uplot}/uPlot.iife.min.js")
  message(STATUS "uPlot not in ${TESSERA_VENDOR_DIR}: running Util/fetchViewerPackages.sh")
  execute_process(COMMAND "${CMAKE_SOURCE_DIR}/Util/fetchViewerPackages.sh" "${TESSERA_VENDOR_DIR}"
                  RESULT_VARIABLE fetched)
  if(NOT EXISTS "${uplot}/uPlot.iife.min.js")
    message(FATAL_ERROR "report.html needs uPlot: Util/fetchViewerPackages.sh ${TESSERA_VENDOR_DIR} failed "
                        "(it installs the npm packages uplot and playwright-core; is the npm registry reachable?)")
  endif()
endif()

set(viewer "${CMAKE_SOURCE_DIR}/Src/Evaluation/Viewer")
# The page's order: styles, then the library before the scripts that use it.
set(viewer_files "${viewer}/viewer.html" "${uplot}/uPlot.min.css" "${viewer}/viewer.css" "${uplot}/uPlot.iife.min.js"
                 "${viewer}/field.js" "${viewer}/camera.js" "${viewer}/timeline.js" "${viewer}/viewer.js")
set(viewer_source "${CMAKE_BINARY_DIR}/Generated/ViewerAssets.cpp")
add_custom_command(
  OUTPUT "${viewer_source}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${viewer_source}" "-DFILES=${viewer_files}" -P
          "${CMAKE_SOURCE_DIR}/Make/cmake/EmbedText.cmake"
  DEPENDS ${viewer_files} "${CMAKE_SOURCE_DIR}/Make/cmake/EmbedText.cmake"
  COMMENT "Embedding the match viewer's files"
  VERBATIM)
target_sources(TesseraEvaluation PRIVATE "${viewer_source}")
