#include "pipeline/pixellaser.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/illumination.hpp"
#include "pipeline/pixellaser_steps.hpp"

namespace monoscan::pipeline {

struct PixelLaserScanner::Impl {
    PixelLaserConfig config;
    CameraModel camera;
    std::optional<camera::RowRangeFit> fit;
    classify::KnnRatioClassifier classifier;
    features::PatchFeatureExtractor extractor;
    segment::ColumnSearcher searcher;
    scan::BeamLayout layout;
    std::vector<int> lefts;  // patch left edges of the layout's columns
    Result result;
    cv::Mat frame;  // header of the last scanned frame (for patch_score)
    cv::Mat lit;    // the frame after illumination normalisation (lightmap_strength > 0)
    bool have_frame = false;

    static segment::ColumnSearchConfig search_config(const PixelLaserModel& m,
                                                     const CameraModel& camera,
                                                     const scan::BeamLayout& layout) {
        segment::ColumnSearchConfig c = m.config.search;
        // No floor above the horizon: search only below it.
        c.top_row = std::max(c.top_row, layout.horizon_row);
        if (c.top_row > camera.height - c.patch_size) {
            throw std::invalid_argument(
                "camera: fewer than one patch of image rows lies below the horizon (row " +
                std::to_string(layout.horizon_row) + " of " + std::to_string(camera.height) + ")");
        }
        return c;
    }

    Impl(const PixelLaserModel& m, const CameraModel& cam, scan::BeamLayout lay)
        : config(m.config),
          camera(cam),
          classifier(detail::make_classifier(m)),
          extractor(m.config.features),
          searcher(search_config(m, cam, lay)),
          layout(std::move(lay)),
          lefts(segment::patch_lefts(layout.columns, cam.width, m.config.search.patch_size)) {}
};

namespace {
scan::BeamLayout checked_layout(const PixelLaserModel& model, const CameraModel& camera) {
    model.validate();
    camera.validate();
    if (model.image_width > 0 &&
        (model.image_width != camera.width || model.image_height != camera.height)) {
        throw std::invalid_argument(
            "the model was trained on " + std::to_string(model.image_width) + "x" +
            std::to_string(model.image_height) + " images but the camera is " +
            std::to_string(camera.width) + "x" + std::to_string(camera.height));
    }
    return scan::beam_columns(camera, model.config.search.columns, model.config.search.patch_size);
}
}  // namespace

PixelLaserScanner::PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera)
    : impl_(std::make_unique<Impl>(model, camera, checked_layout(model, camera))) {}

PixelLaserScanner::PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera,
                                     const camera::RowRangeFit& fit)
    : PixelLaserScanner(model, camera) {
    if (!fit.ok) throw std::invalid_argument("row-range fit is not ok: " + fit.reason);
    impl_->fit = fit;
}

PixelLaserScanner::~PixelLaserScanner() = default;

const PixelLaserScanner::Result& PixelLaserScanner::scan(const cv::Mat& bgr, double stamp) {
    Impl& m = *impl_;
    if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols != m.camera.width ||
        bgr.rows != m.camera.height) {
        throw std::invalid_argument("scan: the image must be 8-bit BGR of the camera's size " +
                                    std::to_string(m.camera.width) + "x" +
                                    std::to_string(m.camera.height));
    }
    // Features only for the patches the search can visit (the strips of its columns), lazily
    // from the bottom: the search extends them upward as needed.
    const int s = m.config.search.patch_size;
    // The frame as the model was trained on it (illumination normalised or as it is).
    const cv::Mat& image = normalise_illumination(bgr, m.config.lightmap_strength, m.lit);
    m.extractor.prepare_strips(image, m.camera.height - s, s, m.lefts);
    m.frame = image;
    m.have_frame = true;
    // PixelLaser 2.4: bottom-up column search with edge snapping.
    m.searcher.search(image, m.extractor, m.classifier, m.layout.columns, m.result.boundary);
    if (m.config.superpixels.region_size_px > 0)  // beyond the paper: superpixel_vote.hpp
        segment::superpixel_vote_frame(image, m.searcher.config(), m.config.superpixels,
                                       m.result.boundary);
    // PixelLaser 2.5: boundary rows -> ranges.
    m.result.scan =
        m.fit ? scan::boundary_to_scan(m.result.boundary, m.layout, *m.fit, m.config.scan, stamp)
              : scan::boundary_to_scan(m.result.boundary, m.layout, m.camera, m.config.scan, stamp);
    return m.result;
}

double PixelLaserScanner::patch_score(int x, int y) const { return patch_details(x, y).score; }

classify::KnnScore PixelLaserScanner::patch_details(int x, int y) const {
    Impl& m = *impl_;
    if (!m.have_frame) throw std::invalid_argument("patch_score: call scan() first");
    const int s = m.config.search.patch_size;
    if (x < 0 || y < 0 || x + s > m.camera.width || y + s > m.camera.height) {
        throw std::invalid_argument("patch_score: the patch does not fit in the image");
    }
    // Any patch: the strips of the search may not hold it, then prepare the whole frame.
    if (m.extractor.strip_mode() &&
        !m.extractor.patch_fits(x, std::max(y, m.extractor.prepared_top()), s)) {
        m.extractor.prepare_rows(m.frame, y);
    }
    m.extractor.extend_up(y);
    std::vector<float> f(static_cast<std::size_t>(m.extractor.dims()));
    m.extractor.compute(x, y, s, f.data());
    return m.classifier.score_details(f.data());
}

bool PixelLaserScanner::patch_traversable(int x, int y) const {
    return patch_score(x, y) >= impl_->config.knn.threshold;
}

const PixelLaserConfig& PixelLaserScanner::config() const { return impl_->config; }
const scan::BeamLayout& PixelLaserScanner::layout() const { return impl_->layout; }
std::size_t PixelLaserScanner::classified_patches() const {
    return impl_->searcher.classified_patches();
}

}  // namespace monoscan::pipeline
