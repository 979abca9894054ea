// KITTI road calibration files (import kitti): the P2 and Tr_cam_to_road rows.
#include "fuzz_util.hpp"
#include "io/kitti_calib.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("calib.txt", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_kitti_calib_row(path, "P2", 12); });
    fuzz::refuse_or_accept([&] { io::read_kitti_calib_row(path, "Tr_cam_to_road", 12); });
    return 0;
}
