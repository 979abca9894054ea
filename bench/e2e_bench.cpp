// End-to-end PixelLaser timing: median time per frame of PixelLaserScanner::scan() (prepare +
// column search + boundary -> scan, one thread) at 32 columns and at every column, against the
// floor measured in the same run: one 3x3 cv::filter2D pass over the same colour frame
// (DESIGN.md "Benchmarks": performance claims are ratios measured in one run). Also the model
// file's size and load time (read + k-d trees built).
//
// Usage: bench_e2e <dataset dir> <model.yaml> [max frames] [columns: 32, 0 (= every) or both]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "io/dataset.hpp"
#include "io/images.hpp"
#include "io/model_file.hpp"
#include "io/pixellaser_model.hpp"
#include "pipeline/pixellaser.hpp"

namespace {
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    using namespace monoscan;
    if (argc < 3) {
        std::cerr << "usage: bench_e2e <dataset dir> <model.yaml> [max frames] [columns]\n";
        return 2;
    }
    cv::setNumThreads(0);  // one thread: the floor and the pipeline alike
    try {
        const io::Dataset dataset = io::read_dataset(argv[1]);
        const std::filesystem::path model_path = argv[2];
        const int max_frames = argc > 3 ? std::stoi(argv[3]) : 30;
        // One column count (a profiler's run), or both.
        std::vector<int> column_counts{32, 0};
        if (argc > 4) column_counts = {std::stoi(argv[4])};

        const CameraModel& cam = dataset.info.camera;
        // Load = read the file + build the classifier's two k-d trees (a ready scanner).
        std::vector<double> load_ms;
        pipeline::PixelLaserModel model;
        for (int i = 0; i < 5; ++i) {
            const auto t0 = Clock::now();
            model = io::load_pixellaser_model(model_path);
            const pipeline::PixelLaserScanner ready(model, cam);
            load_ms.push_back(ms_since(t0));
        }
        std::vector<cv::Mat> frames;
        for (const auto& f : dataset.frames) {
            if (static_cast<int>(frames.size()) >= max_frames) break;
            frames.push_back(io::read_color_image(dataset.resolve(f.image), cam.width, cam.height));
        }

        // The floor: one 3x3 filter pass over a colour frame.
        const cv::Mat kernel = (cv::Mat_<float>(3, 3) << 1, 2, 1, 2, 4, 2, 1, 2, 1) / 16.0f;
        cv::Mat filtered;
        std::vector<double> floor_ms;
        for (int rep = 0; rep < 5; ++rep)
            for (const auto& f : frames) {
                const auto t0 = Clock::now();
                cv::filter2D(f, filtered, -1, kernel);
                floor_ms.push_back(ms_since(t0));
            }
        const double floor = median(floor_ms);

        std::printf("frames %zu (%dx%d), model %s: %.1f kB, load median %.2f ms\n", frames.size(),
                    cam.width, cam.height, model_path.filename().string().c_str(),
                    static_cast<double>(std::filesystem::file_size(model_path)) / 1024.0,
                    median(load_ms));
        std::printf("%-28s %12s %14s %10s\n", "stage", "median ms", "x 3x3 filter", "patches");
        std::printf("%-28s %12.3f %14.1f %10s\n", "3x3 filter2D (floor)", floor, 1.0, "-");
        for (const int columns : column_counts) {
            pipeline::PixelLaserModel m = model;
            m.config.search.columns = columns;
            pipeline::PixelLaserScanner scanner(m, cam);
            (void)scanner.scan(frames.front(), 0.0);  // warm-up: buffers allocated once
            std::vector<double> t;
            std::vector<double> patches;
            for (int rep = 0; rep < 2; ++rep)
                for (const auto& f : frames) {
                    const auto t0 = Clock::now();
                    (void)scanner.scan(f, 0.0);
                    t.push_back(ms_since(t0));
                    patches.push_back(static_cast<double>(scanner.classified_patches()));
                }
            const std::string name = columns == 0
                                         ? "scan, all " + std::to_string(cam.width) + " columns"
                                         : "scan, " + std::to_string(columns) + " columns";
            std::printf("%-28s %12.3f %14.1f %10.0f\n", name.c_str(), median(t), median(t) / floor,
                        median(patches));
        }
    } catch (const std::exception& e) {
        std::cerr << "bench_e2e: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
