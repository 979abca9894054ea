#include "pipeline/patch_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace monoscan::pipeline {

std::vector<PatchSample> evaluation_patches(const FrameTruth& truth, int width, int height,
                                            int patch_size, int patches_per_group, int frame,
                                            bool& around_truth) {
    around_truth = false;
    if (truth.known) {
        bool any = false;
        for (const float r : truth.columns.boundary_row) any = any || std::isfinite(r);
        around_truth = any;
        if (any)
            return sample_training_patches(width, height, truth.columns.boundary_row, patch_size,
                                           patches_per_group,
                                           0x9e3779b9ULL + static_cast<unsigned>(frame));
    }
    std::vector<PatchSample> grid;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 16; ++i)
            grid.push_back({(width - patch_size) * i / 15, (height - patch_size) * j / 7, false});
    return grid;
}

std::optional<bool> true_patch_label(const FrameTruth& truth, int x, int y, int size) {
    if (truth.mask) {
        const Mask& m = *truth.mask;
        int trav = 0, obst = 0;
        for (int r = std::max(0, y); r < std::min(m.height, y + size); ++r)
            for (int c = std::max(0, x); c < std::min(m.width, x + size); ++c) {
                const auto v = m.at(r, c);
                trav += v == Mask::kTraversable;
                obst += v == Mask::kObstacle;
            }
        if (2 * (trav + obst) < size * size) return std::nullopt;
        return trav > obst;
    }
    if (!truth.known) return std::nullopt;
    const int c = x + size / 2;
    if (c < 0 || c >= static_cast<int>(truth.columns.boundary_row.size())) return std::nullopt;
    const float b = truth.columns.boundary_row[static_cast<std::size_t>(c)];
    if (!std::isfinite(b)) {
        if (std::isinf(truth.columns.floor_range_m[static_cast<std::size_t>(c)])) return true;
        return std::nullopt;
    }
    return static_cast<float>(y) + 0.5f * static_cast<float>(size) >= b;
}

FramePatchScores score_frame_patches(const PixelLaserScanner& scanner, const FrameTruth& truth,
                                     int width, int height, int frame) {
    FramePatchScores scores;
    const int size = scanner.config().search.patch_size;
    bool around_truth = false;
    for (const auto& p : evaluation_patches(
             truth, width, height, size, scanner.config().patches_per_group, frame, around_truth)) {
        const auto label = true_patch_label(truth, p.x, p.y, size);
        if (!label) continue;
        const bool predicted = scanner.patch_traversable(p.x, p.y);
        scores.outcomes.push_back({*label, predicted});
        if (*label != predicted) scores.wrong.emplace_back(p.x, p.y, size, size);
    }
    return scores;
}

}  // namespace monoscan::pipeline
