#include "io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace monoscan::io {

Progress::Progress(std::string label, std::size_t total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      enabled_(!quiet && isatty(fileno(stdout)) && isatty(fileno(stderr))),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::tick(std::size_t n) {
    done_ += n;
    draw(done_ >= total_);
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    if (!enabled_) return;
    draw(true);
    std::cerr << '\n' << std::flush;
}

std::string Progress::render(const std::string& label, std::size_t done, std::size_t total,
                             double seconds, int width) {
    total = std::max(total, done);  // a total that was only an estimate (a video's frame count)
    const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
    const int filled = static_cast<int>(fraction * width + 0.5);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(static_cast<std::size_t>(width), '.');
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    char tail[96];
    std::snprintf(tail, sizeof tail, " %zu/%zu  %.1f/s  ETA %.0fs", done, total, rate, eta);
    return label + " [" + bar + "]" + tail;
}

void Progress::draw(bool force) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    std::cerr << '\r' << render(label_, done_, total_, seconds) << "\033[K" << std::flush;
}

}  // namespace monoscan::io
