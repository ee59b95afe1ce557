# OpenCV modules without the full libopencv-dev metapackage (whose CMake config drags in ~150
# packages, VTK included): Debian's per-module -dev packages ship headers and libraries but no
# CMake config, so each module used becomes an imported target omniumi::opencv_<module>.
find_path(OMNIUMI_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module ${OMNIUMI_OPENCV_MODULES})
  find_library(OMNIUMI_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(omniumi::opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(omniumi::opencv_${module} PROPERTIES
    IMPORTED_LOCATION ${OMNIUMI_OPENCV_${module}_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OMNIUMI_OPENCV_INCLUDE_DIR}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OMNIUMI_OPENCV_INCLUDE_DIR})
endforeach()
