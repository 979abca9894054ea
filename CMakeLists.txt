cmake_minimum_required(VERSION 3.25)
project(monoscan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Laser-like range scans, maps and localization from one ordinary camera")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" MONOSCAN_TOP_LEVEL)
option(MONOSCAN_BUILD_TESTS "Build the GoogleTest suite" ${MONOSCAN_TOP_LEVEL})
option(MONOSCAN_BUILD_BENCH "Build the Google Benchmark programs" ${MONOSCAN_TOP_LEVEL})
option(MONOSCAN_WERROR "Treat warnings as errors (CI)" OFF)
option(MONOSCAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MONOSCAN_TEST_PER_CASE
       "One CTest entry (and process) per test case instead of per test executable" OFF)
# The Python module (python/, docs/python.md): on where pybind11 and numpy are found. It links
# the static module libraries into a shared object, so they are then built position-independent.
option(MONOSCAN_WITH_PYTHON "Build the Python module (pybind11, numpy)" ON)
# libtorch (Debian libtorch-dev, CPU): the terrain autoencoder (Zeltner 3.2.2, docs/autoencoder.md),
# in a module the CLI loads on first use (apps/monoscan/autoencoder_module.hpp), which links the
# static module libraries as well. Optional: without it the autoencoder is left out.
option(MONOSCAN_WITH_TORCH "Build the libtorch autoencoder (src/autoencoder)" ON)
if(MONOSCAN_WITH_PYTHON OR MONOSCAN_WITH_TORCH)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/monoscan.cmake)

# Dependencies: every one is a Debian package installed by scripts/install-deps.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)   # linear algebra for poses, planes, PCA
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d videoio)  # images, calibration, video import
find_package(yaml-cpp REQUIRED)                # dataset.yaml, world files, configs
find_package(nlohmann_json 3 REQUIRED)         # scans.jsonl, eval metrics
find_package(CLI11 REQUIRED)                   # the command-line interface
find_package(ZLIB REQUIRED)                    # gzip CARMEN logs
find_package(TBB REQUIRED)                     # parallel loops (renderer, batch scan)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)  # k-d trees for the kNN classifier
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)      # SVM with probabilities (DCT classifier)
find_library(LIBSVM_LIBRARY svm REQUIRED)
if(MONOSCAN_WITH_TORCH)
  find_package(Torch QUIET)
  if(NOT Torch_FOUND)
    message(STATUS "libtorch not found: MONOSCAN_WITH_TORCH turns itself off")
    set(MONOSCAN_WITH_TORCH OFF)
  endif()
endif()
# Optional: the ROS 1 node and rosbag input/output (docs/ros.md); turns itself off without ROS.
option(MONOSCAN_WITH_ROS "Build monoscan_node and rosbag support (Debian's ROS 1 packages)" ON)
if(MONOSCAN_WITH_ROS)
  include(cmake/ros.cmake)
endif()

# Modules, each using only modules above it. pipeline composes the algorithms and does no I/O;
# io, after it, reads and writes every format, the models and metrics of pipeline included.
add_subdirectory(src/core)
add_subdirectory(src/camera)
add_subdirectory(src/features)
add_subdirectory(src/classify)
add_subdirectory(src/segment)
add_subdirectory(src/scan)
add_subdirectory(src/selfsup)  # labels from range sensors (Maier et al. IV-A, IV-D)
add_subdirectory(src/cluster)  # unsupervised terrain clusters in a feature space (Zeltner)
if(MONOSCAN_WITH_TORCH)
  add_subdirectory(src/autoencoder)  # the convolutional autoencoder's features (libtorch)
endif()
add_subdirectory(src/mapping)
add_subdirectory(src/localization)
add_subdirectory(src/planning)
add_subdirectory(src/slam)  # particle-filter SLAM, the CoreSLAM-style mapper, Manhattan heading
add_subdirectory(src/sim)
add_subdirectory(src/pipeline)
add_subdirectory(src/io)        # every file format, pipeline's models and metrics included
add_subdirectory(src/drive)  # closed-loop driving in the simulator (uses pipeline)
if(MONOSCAN_WITH_ROS)
  add_subdirectory(src/ros1)  # ROS 1 messages, the node, bags (C++17: cmake/ros.cmake)
  add_subdirectory(apps/monoscan_node)
endif()
add_subdirectory(apps/monoscan)
if(MONOSCAN_WITH_PYTHON)
  add_subdirectory(python)  # the Python module (docs/python.md), where pybind11 is found
endif()

if(MONOSCAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(MONOSCAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Fuzz targets (fuzz/, docs/robustness.md): libFuzzer programs with -DMONOSCAN_BUILD_FUZZ=ON
# and clang (scripts/fuzz); with the sanitized tests, replays of their committed corpus (without
# the sanitizers a replay finds only crashes, which the sanitized one finds too).
option(MONOSCAN_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz)" OFF)
if(MONOSCAN_BUILD_FUZZ OR (MONOSCAN_BUILD_TESTS AND MONOSCAN_SANITIZE))
  add_subdirectory(fuzz)
endif()
