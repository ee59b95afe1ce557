# The third-party libraries every omniumi library links, found once for the main project and
# for the libFuzzer project (fuzz/CMakeLists.txt), which builds the same src/ libraries.
# All Debian 12 packages (scripts/install-deps), included as SYSTEM so that our -Werror applies to
# our code only. Sets OMNIUMI_ROOT (the repository) and the option OMNIUMI_WITH_MPI.
get_filename_component(OMNIUMI_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(Threads REQUIRED)
# Policy servers: ZeroMQ (cppzmq over libzmq) carrying MessagePack (msgpack-cxx, header-only,
# used without Boost).
find_package(cppzmq REQUIRED)
find_package(msgpack REQUIRED CONFIG NAMES msgpack msgpackc-cxx)
# Datasets (omniumi record): the HDF5 C library.
find_package(HDF5 REQUIRED COMPONENTS C)
# Gain tuning (omniumi tune): NLopt. libnlopt-cxx-dev ships nlopt.hpp and NLopt::nlopt_cxx; the C
# package's config (NLopt::nlopt) may be found first and serves the same header-only C++ API.
find_package(NLopt REQUIRED CONFIG)
if(TARGET NLopt::nlopt_cxx)
  set(OMNIUMI_NLOPT NLopt::nlopt_cxx)
else()
  set(OMNIUMI_NLOPT NLopt::nlopt)
endif()
# MPI (Debian's OpenMPI) spreads `omniumi bench` over processes under mpirun; on when found.
find_package(MPI COMPONENTS CXX QUIET)
option(OMNIUMI_WITH_MPI "Build omniumi bench with MPI (mpirun -n K)" ${MPI_CXX_FOUND})
if(OMNIUMI_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "OMNIUMI_WITH_MPI=ON but no MPI found: run scripts/install-deps "
                      "(libopenmpi-dev) or configure with -DOMNIUMI_WITH_MPI=OFF")
endif()
message(STATUS "omniumi: MPI ${OMNIUMI_WITH_MPI}")
set(OMNIUMI_OPENCV_MODULES core imgproc imgcodecs calib3d videoio)
include(${CMAKE_CURRENT_LIST_DIR}/OmniumiOpenCV.cmake)

# urdfdom's config exports plain variables; wrap them in one imported target. TinyXML (urdfdom's
# own parser, libtinyxml-dev, a dependency of liburdfdom-dev) reads the joint graph first.
find_library(OMNIUMI_TINYXML tinyxml REQUIRED)
add_library(omniumi_urdfdom INTERFACE)
target_include_directories(omniumi_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(omniumi_urdfdom INTERFACE ${urdfdom_LIBRARIES} ${OMNIUMI_TINYXML})
