# One folder an app; each is listed here with what it links.
function(tessera_app name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

tessera_app(tessera-graph TesseraModules)

if(NOT TESSERA_ROBOT_ONLY)
  # Simulator apps go here.
endif()
