# The fuzz targets and what each is built from, for fuzz/CMakeLists.txt (the libFuzzer build;
# scripts/fuzz reads the target list from here too). Expects SRC (src/). tests/CMakeLists.txt
# builds the same harnesses against the project's own libraries for the ctest replay: a new
# target goes in both.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(msgpack REQUIRED CONFIG NAMES msgpack msgpackc-cxx)
find_package(urdfdom REQUIRED)
find_library(OMNIUMI_TINYXML tinyxml REQUIRED)

set(OMNIUMI_FUZZ_TARGETS policy_reply urdf)
# Replies a policy server sends: MessagePack decoding, arrays, action chunks, error texts.
set(OMNIUMI_FUZZ_policy_reply_SOURCES ${SRC}/policy/protocol.cc ${SRC}/policy/wire.cc
    ${SRC}/tasks/action.cc ${SRC}/core/rotation.cc ${SRC}/core/status.cc)
set(OMNIUMI_FUZZ_policy_reply_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json msgpackc-cxx)
# URDF text into the kinematic model (urdfdom + our checks and walks).
set(OMNIUMI_FUZZ_urdf_SOURCES ${SRC}/control/robot_model.cc ${SRC}/control/kinematics.cc
    ${SRC}/core/rotation.cc
    ${SRC}/core/status.cc)
set(OMNIUMI_FUZZ_urdf_DEPS Eigen3::Eigen ${urdfdom_LIBRARIES} ${OMNIUMI_TINYXML})
set(OMNIUMI_FUZZ_urdf_INCLUDES ${urdfdom_INCLUDE_DIRS})
