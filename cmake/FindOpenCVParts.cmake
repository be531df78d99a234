# Finds the OpenCV 4 modules seekbench uses from Debian's per-module -dev packages
# (libopencv-{core,imgproc,imgcodecs,videoio,ml,objdetect}-dev), which ship no CMake config.
find_path(OpenCVParts_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_ocv_libs)
foreach(m core imgproc imgcodecs videoio ml objdetect)
  find_library(OpenCVParts_${m}_LIBRARY opencv_${m})
  list(APPEND _ocv_libs OpenCVParts_${m}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVParts REQUIRED_VARS OpenCVParts_INCLUDE_DIR ${_ocv_libs})
if(OpenCVParts_FOUND)
  foreach(m core imgproc imgcodecs videoio ml objdetect)
    if(NOT TARGET opencv::${m})
      add_library(opencv::${m} UNKNOWN IMPORTED)
      set_target_properties(opencv::${m} PROPERTIES IMPORTED_LOCATION ${OpenCVParts_${m}_LIBRARY}
                            INTERFACE_INCLUDE_DIRECTORIES ${OpenCVParts_INCLUDE_DIR})
    endif()
  endforeach()
endif()
