# Finds OpenCV's core, imgproc and imgcodecs from Debian's small -dev packages, which
# ship headers and libraries but no OpenCVConfig.cmake (that comes only with the big
# libopencv-dev). A full installation's config file is used when there is one.
# Defines OpenCV_FOUND and an imported target opencv_<component> per component.
find_package(OpenCV CONFIG QUIET COMPONENTS ${OpenCV_FIND_COMPONENTS})
if(OpenCV_FOUND)
  return()
endif()

find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(OpenCV_LIBS)
set(_missing)
# core first: the other components' targets link it.
list(REMOVE_ITEM OpenCV_FIND_COMPONENTS core)
list(PREPEND OpenCV_FIND_COMPONENTS core)
foreach(component IN LISTS OpenCV_FIND_COMPONENTS)
  find_library(OpenCV_${component}_LIBRARY opencv_${component})
  if(OpenCV_${component}_LIBRARY AND OpenCV_INCLUDE_DIR)
    if(NOT TARGET opencv_${component})
      add_library(opencv_${component} UNKNOWN IMPORTED)
      set_target_properties(opencv_${component} PROPERTIES
        IMPORTED_LOCATION ${OpenCV_${component}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIR})
      if(NOT component STREQUAL "core")
        set_target_properties(opencv_${component} PROPERTIES INTERFACE_LINK_LIBRARIES opencv_core)
      endif()
    endif()
    list(APPEND OpenCV_LIBS opencv_${component})
  else()
    list(APPEND _missing ${component})
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCV REQUIRED_VARS OpenCV_INCLUDE_DIR OpenCV_LIBS
  REASON_FAILURE_MESSAGE "missing components: ${_missing} (Debian: libopencv-<component>-dev)")
