#include "classify/patch_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace monoscan::classify {

PatchGrid PatchGrid::over(int width, int height, int patch_px, int stride_px) {
    if (patch_px < 1 || stride_px < 1) throw std::invalid_argument("patch and stride must be >= 1");
    if (width < patch_px || height < patch_px)
        throw std::invalid_argument("PatchGrid: image smaller than one patch");
    PatchGrid g;
    g.patch_px = patch_px;
    g.stride_px = stride_px;
    g.width = width;
    g.height = height;
    g.nx = (width - patch_px) / stride_px + 1;
    g.ny = (height - patch_px) / stride_px + 1;
    return g;
}

cv::Mat patch_labels(const Mask& mask, const PatchGrid& grid, double class_fraction,
                     double min_labelled_fraction) {
    if (mask.width != grid.width || mask.height != grid.height)
        throw std::invalid_argument("patch_labels: mask size differs from the grid's image");
    // Integral images of the two classes make every patch's counts O(1).
    cv::Mat trav(mask.height, mask.width, CV_8U), obst(mask.height, mask.width, CV_8U);
    for (int v = 0; v < mask.height; ++v)
        for (int u = 0; u < mask.width; ++u) {
            trav.at<std::uint8_t>(v, u) = mask.at(v, u) == Mask::kTraversable;
            obst.at<std::uint8_t>(v, u) = mask.at(v, u) == Mask::kObstacle;
        }
    cv::Mat it, io;
    cv::integral(trav, it, CV_32S);
    cv::integral(obst, io, CV_32S);
    auto box = [&](const cv::Mat& I, int x, int y) {
        const int s = grid.patch_px;
        return I.at<int>(y + s, x + s) - I.at<int>(y, x + s) - I.at<int>(y + s, x) +
               I.at<int>(y, x);
    };
    const double area = static_cast<double>(grid.patch_px) * grid.patch_px;
    cv::Mat labels(grid.ny, grid.nx, CV_8S, cv::Scalar(-1));
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const int x = i * grid.stride_px, y = j * grid.stride_px;
            const double t = box(it, x, y), o = box(io, x, y);
            const double labelled = t + o;
            if (labelled < min_labelled_fraction * area || labelled == 0) continue;
            // Maier et al. IV-B.3: more than theta_P of the labelled pixels share a class.
            if (t > class_fraction * labelled)
                labels.at<std::int8_t>(j, i) = 1;
            else if (o > class_fraction * labelled)
                labels.at<std::int8_t>(j, i) = 0;
        }
    return labels;
}

cv::Mat patch_mean_per_pixel(const cv::Mat& patch_values, const PatchGrid& grid) {
    if (patch_values.type() != CV_32FC1 || patch_values.rows != grid.ny ||
        patch_values.cols != grid.nx)
        throw std::invalid_argument("patch_mean_per_pixel: values must be ny x nx CV_32FC1");
    cv::Mat sum(grid.height, grid.width, CV_32F, cv::Scalar(0));
    cv::Mat n(grid.height, grid.width, CV_32F, cv::Scalar(0));
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const float p = patch_values.at<float>(j, i);
            if (std::isnan(p)) continue;
            const cv::Rect r(i * grid.stride_px, j * grid.stride_px, grid.patch_px, grid.patch_px);
            sum(r) += p;
            n(r) += 1.0f;
        }
    cv::Mat out(grid.height, grid.width, CV_32F);
    for (int v = 0; v < grid.height; ++v)
        for (int u = 0; u < grid.width; ++u) {
            const float c = n.at<float>(v, u);
            out.at<float>(v, u) =
                c > 0 ? sum.at<float>(v, u) / c : std::numeric_limits<float>::quiet_NaN();
        }
    return out;
}

cv::Mat patch_bilinear_per_pixel(const cv::Mat& patch_values, const PatchGrid& grid) {
    if (patch_values.type() != CV_32FC1 || patch_values.rows != grid.ny ||
        patch_values.cols != grid.nx)
        throw std::invalid_argument("patch_bilinear_per_pixel: values must be ny x nx CV_32FC1");
    // Patch (i, j) is centred on pixel (stride i + (patch - 1) / 2, stride j + (patch - 1) / 2).
    const double c0 = 0.5 * (grid.patch_px - 1);
    auto axis = [&](int n, int size, std::vector<int>& i0, std::vector<float>& w) {
        i0.resize(static_cast<std::size_t>(size));
        w.resize(static_cast<std::size_t>(size));
        for (int p = 0; p < size; ++p) {
            const double g = std::clamp((p - c0) / grid.stride_px, 0.0, static_cast<double>(n - 1));
            const int a = std::min(static_cast<int>(g), std::max(0, n - 2));
            i0[static_cast<std::size_t>(p)] = a;
            w[static_cast<std::size_t>(p)] = n > 1 ? static_cast<float>(g - a) : 0.0f;
        }
    };
    std::vector<int> ix, iy;
    std::vector<float> wx, wy;
    axis(grid.nx, grid.width, ix, wx);
    axis(grid.ny, grid.height, iy, wy);
    cv::Mat out(grid.height, grid.width, CV_32F);
    for (int v = 0; v < grid.height; ++v) {
        const int j = iy[static_cast<std::size_t>(v)];
        const int j1 = std::min(j + 1, grid.ny - 1);
        const float b = wy[static_cast<std::size_t>(v)];
        const float* r0 = patch_values.ptr<float>(j);
        const float* r1 = patch_values.ptr<float>(j1);
        float* o = out.ptr<float>(v);
        for (int u = 0; u < grid.width; ++u) {
            const int i = ix[static_cast<std::size_t>(u)];
            const int i1 = std::min(i + 1, grid.nx - 1);
            const float a = wx[static_cast<std::size_t>(u)];
            o[u] = (1 - b) * ((1 - a) * r0[i] + a * r0[i1]) + b * ((1 - a) * r1[i] + a * r1[i1]);
        }
    }
    return out;
}

cv::Mat pixel_mean_per_patch(const cv::Mat& pixels, const PatchGrid& grid) {
    if (pixels.type() != CV_32FC1 || pixels.cols != grid.width || pixels.rows != grid.height)
        throw std::invalid_argument(
            "pixel_mean_per_patch: pixels must be CV_32FC1 of the image size");
    cv::Mat finite = pixels.clone(), valid(pixels.size(), CV_32F);
    for (int v = 0; v < pixels.rows; ++v)
        for (int u = 0; u < pixels.cols; ++u) {
            const bool ok = !std::isnan(pixels.at<float>(v, u));
            valid.at<float>(v, u) = ok ? 1.0f : 0.0f;
            if (!ok) finite.at<float>(v, u) = 0.0f;
        }
    cv::Mat is, in;
    cv::integral(finite, is, CV_64F);
    cv::integral(valid, in, CV_64F);
    const int s = grid.patch_px;
    auto box = [&](const cv::Mat& I, int x, int y) {
        return I.at<double>(y + s, x + s) - I.at<double>(y, x + s) - I.at<double>(y + s, x) +
               I.at<double>(y, x);
    };
    cv::Mat out(grid.ny, grid.nx, CV_32F);
    for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
            const int x = i * grid.stride_px, y = j * grid.stride_px;
            const double c = box(in, x, y);
            out.at<float>(j, i) = c > 0 ? static_cast<float>(box(is, x, y) / c)
                                        : std::numeric_limits<float>::quiet_NaN();
        }
    return out;
}

}  // namespace monoscan::classify
