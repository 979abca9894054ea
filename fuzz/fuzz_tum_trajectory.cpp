// TUM RGB-D ground-truth trajectories (import rgbd).
#include "fuzz_util.hpp"
#include "io/tum_trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path =
        fuzz::write_input("groundtruth.txt", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_tum_trajectory(path); });
    return 0;
}
