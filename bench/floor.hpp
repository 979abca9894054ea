#pragma once
// The floor every performance ratio is measured against (DESIGN.md, Benchmarks): one pass of a
// 3x3 filter over a 640x480 colour frame with OpenCV's filter2D. Each benchmark program includes
// this header once, so its ratios compare against the same code measured in the same run.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

inline void BM_Floor_Filter3x3_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    cv::Mat frame(480, 640, CV_8UC3);
    cv::RNG rng(1);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 255);
    const cv::Mat kernel = cv::Mat::ones(3, 3, CV_32F) / 9.0f;
    cv::Mat out;
    for (auto _ : state) {
        cv::filter2D(frame, out, -1, kernel);
        benchmark::DoNotOptimize(out.data);
    }
}
BENCHMARK(BM_Floor_Filter3x3_640x480)->Unit(benchmark::kMillisecond);
