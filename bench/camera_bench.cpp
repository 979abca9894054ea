// Undistortion + inverse perspective mapping of a 640x480 frame (Visual SLAM with cheap
// cameras 3), each as one cv::remap through maps cached at start-up, reported as a ratio to the
// floor benchmark (one 3x3 filter pass, bench/floor.hpp) measured in the same run.
//
// The floor benchmark comes from bench/floor.hpp, so the ratio always compares against the
// same code.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/ipm.hpp"
#include "camera/undistort.hpp"

#include "floor.hpp"
#include "ratio_reporter.hpp"

namespace {

monoscan::CameraModel bench_camera() {
    monoscan::CameraModel cam;  // 640x480
    cam.fx = 530, cam.fy = 528, cam.cx = 322, cam.cy = 241;
    cam.distortion = {-0.2, 0.05, 0.001, -0.0005, 0.0};
    cam.mounting.height_m = 0.4;
    cam.mounting.pitch_rad = 14 * std::numbers::pi / 180;
    cam.mounting.roll_rad = 3 * std::numbers::pi / 180;
    return cam;
}

cv::Mat bench_frame() {
    cv::Mat frame(480, 640, CV_8UC3);
    cv::RNG rng(1);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 255);
    return frame;
}

// Undistort (with roll correction) then the bird's-eye view of the rectified frame: the
// full "undistort + IPM" step, two remaps.
void BM_Camera_UndistortIpm_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const monoscan::camera::Undistorter undistort(bench_camera(), true);
    monoscan::camera::BirdsEyeConfig cfg;  // 1 cm cells, 0.3..4 m ahead, 4 m wide: 370x400
    const monoscan::camera::BirdsEyeView birds_eye(undistort.rectified_camera(), cfg);
    const cv::Mat frame = bench_frame();
    cv::Mat rectified, top;
    for (auto _ : state) {
        undistort.apply(frame, rectified);
        birds_eye.apply(rectified, top);
        benchmark::DoNotOptimize(top.data);
    }
}
BENCHMARK(BM_Camera_UndistortIpm_640x480)->Unit(benchmark::kMillisecond);

// Undistortion alone (cached maps).
void BM_Camera_Undistort_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const monoscan::camera::Undistorter undistort(bench_camera(), true);
    const cv::Mat frame = bench_frame();
    cv::Mat rectified;
    for (auto _ : state) {
        undistort.apply(frame, rectified);
        benchmark::DoNotOptimize(rectified.data);
    }
}
BENCHMARK(BM_Camera_Undistort_640x480)->Unit(benchmark::kMillisecond);

// Bird's-eye view straight from the raw frame (distortion folded into the map): IPM in one
// remap.
void BM_Camera_BirdsEyeFromRaw_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const monoscan::camera::BirdsEyeView birds_eye(bench_camera());
    const cv::Mat frame = bench_frame();
    cv::Mat top;
    for (auto _ : state) {
        birds_eye.apply(frame, top);
        benchmark::DoNotOptimize(top.data);
    }
}
BENCHMARK(BM_Camera_BirdsEyeFromRaw_640x480)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }
