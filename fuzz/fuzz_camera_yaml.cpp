// Camera files: YAML, OpenCV's layout and ROS camera_info (yaml-cpp), and OpenCV's XML and
// JSON storages (cv::FileStorage).
#include "fuzz_util.hpp"
#include "io/camera_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("camera.yaml", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_camera_yaml(path); });
    fuzz::refuse_or_accept([&] { io::read_calibration_record(path); });
    return 0;
}
