cmake_minimum_required(VERSION 3.25)
project(omniumi VERSION 0.1.0 LANGUAGES C CXX)

# omniumi: a MuJoCo digital twin of the OmniUMI handheld multimodal interface.
# Module layout and the MuJoCo-free rule for core/hal/sensors/control: see README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(OMNIUMI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMNIUMI_BUILD_TESTS "Build the tests" ON)
option(OMNIUMI_BUILD_BENCHMARKS "Build the Google Benchmarks" ON)
# `import omniumi` (pybind11) for Debian's /usr/bin/python3. Not with the sanitizers: an ASan
# module cannot be loaded into a plain interpreter.
if(OMNIUMI_SANITIZE)
  set(omniumi_python_default OFF)
else()
  set(omniumi_python_default ON)
endif()
option(OMNIUMI_WITH_PYTHON "Build the Python module (build/python/omniumi*.so)"
       ${omniumi_python_default})

if(OMNIUMI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/OmniumiTargets.cmake)

# Third-party libraries: all Debian 12 packages (scripts/install-deps). Included as SYSTEM so
# that our -Werror applies to our code only.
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
include(cmake/OmniumiOpenCV.cmake)

# urdfdom's config exports plain variables; wrap them in one imported target. TinyXML (urdfdom's
# own parser, libtinyxml-dev, a dependency of liburdfdom-dev) reads the joint graph first.
find_library(OMNIUMI_TINYXML tinyxml REQUIRED)
add_library(omniumi_urdfdom INTERFACE)
target_include_directories(omniumi_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(omniumi_urdfdom INTERFACE ${urdfdom_LIBRARIES} ${OMNIUMI_TINYXML})

if(OMNIUMI_WITH_PYTHON)
  # pyenv's python may come first on PATH (without numpy): bind to Debian's interpreter.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()
message(STATUS "omniumi: Python module ${OMNIUMI_WITH_PYTHON}")

add_subdirectory(src)

if(OMNIUMI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(OMNIUMI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
