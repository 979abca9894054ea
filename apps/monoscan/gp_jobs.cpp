#include "gp_jobs.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "classify/gaussian_process.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/column_frames.hpp"
#include "io/dataset.hpp"
#include "io/gp_model.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "scan/gp_range.hpp"

namespace monoscan::cli {

namespace {

// Re-throws library misuse caused by the data (no ranges, degenerate or NaN features) as a
// one-line error naming the dataset.
template <typename F>
auto on_dataset(const std::filesystem::path& dir, F&& f) {
    try {
        return f();
    } catch (const std::invalid_argument& e) {
        throw Error(dir.string(), 0, e.what());
    }
}

std::vector<int> every(int step, int width) {
    std::vector<int> cols;
    for (int c = 0; c < width; c += step) cols.push_back(c);
    return cols;
}

// The sparse GP against the exact GP (same hyperparameters) fitted on n training columns, on n
// other training columns: how much the approximation costs.
void report_exact_gap(const scan::TrainingSet& set, const classify::SparseGp& sparse, int n) {
    Eigen::VectorXd y;
    const Eigen::MatrixXd x = classify::random_rows(set.X, 2 * n, 99, &set.y, &y);
    const Eigen::Index k = x.rows() / 2;
    classify::ExactGp exact;
    exact.fit(x.topRows(k), y.head(k), sparse.parts().hyper);
    const auto q = x.bottomRows(x.rows() - k);
    const classify::GpPrediction pe = exact.predict(q), ps = sparse.predict(q);
    const auto rms = [](const Eigen::VectorXd& v) {
        return std::sqrt(v.squaredNorm() /
                         static_cast<double>(std::max<Eigen::Index>(1, v.size())));
    };
    const Eigen::VectorXd yq = y.tail(q.rows());
    std::cout << "exact GP on " << k << " columns vs the sparse GP, on " << q.rows()
              << " others: mean gap rms " << rms(pe.mean - ps.mean) << " m, sigma gap rms "
              << rms((pe.variance.array().sqrt() - ps.variance.array().sqrt()).matrix())
              << " m; rmse to the targets exact " << rms(pe.mean - yq) << " m, sparse "
              << rms(ps.mean - yq) << " m\n";
}

}  // namespace

void run_gp_train(const GpTrainOptions& o, bool quiet) {
    const auto kind = scan::column_feature_kind_from_string(o.features);
    if (!kind) throw UsageError("--features: unknown " + o.features);
    const io::Dataset ds = io::read_dataset(o.dataset);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(ds.frames.size()));
    const io::ColumnFrameSource source(ds);
    scan::GpRangeConfig cfg;
    cfg.features = *kind;
    cfg.gbp = o.gbp;
    cfg.smoothing.length_rad = o.gbp_length_rad;
    cfg.inducing = o.inducing;
    cfg.hyper_subset = o.hyper_subset;
    cfg.range_min_m = ds.info.range_min_m;
    cfg.range_max_m = ds.info.range_max_m;
    const bool panorama = source.kind() == scan::ColumnImageKind::Panorama;
    cfg.pca_row_step = o.pca_row_step > 0 ? o.pca_row_step : (panorama ? 1 : 4);
    const auto t0 = std::chrono::steady_clock::now();

    scan::GpRangeModel model;
    model.image_kind = source.kind();
    model.features = *kind;
    model.pca_row_step = cfg.pca_row_step;
    // Plagemann IV-2: the edge detectors' thresholds, tuned against the laser end points on
    // (a spread-out subset of) the training frames; IV-1: the PCA on the training frames.
    const int n = last - first;
    const int tune_every = std::max(1, n / std::max(1, o.tune_frames));
    std::vector<scan::ColumnImage> tune;
    std::vector<std::vector<float>> tune_rows;
    for (int i = first; i < last; i += tune_every) {
        io::ColumnFrame f = source.load(i, model.edges.lmd, true);
        model.image_width = f.frame_width, model.image_height = f.frame_height;
        tune.push_back(std::move(f.image));
        tune_rows.push_back(f.truth.boundary_row);
    }
    if (*kind != scan::ColumnFeatureKind::Pca) {
        const scan::EdgeSearchResult er = on_dataset(
            o.dataset, [&] { return scan::optimise_edge_params(tune, tune_rows, model.edges); });
        model.edges = er.params;
        std::cout << "edge thresholds (mean capped |row - laser row| px): laws5 "
                  << er.params.laws5_threshold[0] << " (" << er.mean_error_px[0] << "), laws5-lmd "
                  << er.params.laws5_threshold[1] << " (" << er.mean_error_px[1] << "), canny "
                  << er.params.canny_high[0] << " (" << er.mean_error_px[2] << "), canny-lmd "
                  << er.params.canny_high[1] << " (" << er.mean_error_px[3] << ")\n";
    } else {
        model.pca = on_dataset(o.dataset, [&] {
            return scan::fit_column_pca(tune, cfg.pca_row_step, cfg.pca_components, o.pca_columns);
        });
        std::cout << "PCA on " << tune.size() << " frames: " << cfg.pca_components
                  << " components explain " << 100.0 * model.pca->explained_variance()
                  << " % of the strips' variance\n";
    }
    tune.clear();

    scan::TrainingSet set;
    {
        io::Progress progress("gp features", static_cast<std::size_t>(n), quiet);
        for (int i = first; i < last; ++i) {
            const io::ColumnFrame f = source.load(i, model.edges.lmd, true);
            on_dataset(o.dataset, [&] {
                scan::add_training_frame(set, model, f.image,
                                         every(o.column_step, f.image.bgr.cols),
                                         f.truth.floor_range_m, cfg.range_max_m);
                return 0;
            });
            progress.tick();
        }
    }
    on_dataset(o.dataset, [&] {
        scan::fit_range_function(model, set, cfg);
        return 0;
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    io::write_gp_model(o.out, model);
    std::cout << "trained " << scan::to_string(*kind) << (o.gbp ? "+gbp" : "") << " on " << n
              << " frames, " << set.X.rows() << " columns (" << set.columns_no_range
              << " without a range left out) in " << std::setprecision(3) << seconds << " s";
    if (model.gp) {
        const auto& h = model.gp->parts().hyper;
        std::cout << "; sf " << std::exp(h.log_sf) << " m, l " << std::exp(h.log_l) << ", sn "
                  << std::exp(h.log_sn) << " m";
    } else {
        std::cout << "; D = " << model.parametric.m << " / (row - " << model.parametric.horizon_row
                  << ") + " << model.parametric.b << ", rms " << model.parametric.rms_m << " m";
    }
    std::cout << " -> " << o.out.string() << "\n";
    if (o.exact_check > 0 && model.gp) report_exact_gap(set, *model.gp, o.exact_check);
}

void run_gp_scan(const GpScanOptions& o, bool quiet) {
    scan::GpRangeModel model = io::read_gp_model(o.model);
    if (o.gbp && !model.gp)
        throw UsageError("--gbp: the model is not a GP (C1-C4 are not smoothed)");
    model.gbp = model.gbp || o.gbp;
    const io::Dataset ds = io::read_dataset(o.dataset);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(ds.frames.size()));
    const io::ColumnFrameSource source(ds);
    if (source.kind() != model.image_kind)
        throw Error(o.model.string(), 0,
                    std::string("the model was trained on ") + scan::to_string(model.image_kind) +
                        " images, the dataset " + o.dataset.string() + " has " +
                        scan::to_string(source.kind()) + " images");
    const scan::BeamColumns beams =
        on_dataset(o.dataset, [&] { return source.beams(o.beam_step); });
    std::vector<io::ScanRecord> records;
    io::CarmenLog log;
    double predict_ms = 0.0;
    io::Progress progress("gp scan", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        const io::ColumnFrame f = source.load(i, model.edges.lmd, false);
        const auto& rec = ds.frames[static_cast<std::size_t>(i)];
        const auto t0 = std::chrono::steady_clock::now();
        io::ScanRecord sr;
        sr.frame = i;
        sr.scan = on_dataset(o.dataset, [&] {
            return scan::predict_scan(model, f.image, beams, f.frame_width, f.frame_height,
                                      rec.stamp);
        });
        predict_ms +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        sr.columns = beams.columns;
        sr.boundary.assign(beams.columns.size(), std::nanf(""));  // ranges come without rows
        io::CarmenLaser laser;
        laser.scan = sr.scan;
        laser.laser_pose = rec.gt_pose ? *rec.gt_pose : rec.odom.value_or(Pose2{});
        laser.robot_pose = rec.odom.value_or(laser.laser_pose);
        laser.host = "monoscan";
        laser.logger_timestamp = rec.stamp;
        log.lasers.push_back(laser);
        records.push_back(std::move(sr));
        progress.tick();
    }
    progress.finish();
    io::write_scans_jsonl(o.out / "scans.jsonl", records);
    log.odometry = io::carmen_odometry(log.lasers, "monoscan");  // for readers of ODOM lines
    io::write_carmen(o.out / "scans.carmen", log);
    std::cout << "wrote " << records.size() << " scans of " << beams.columns.size() << " beams to "
              << o.out.string() << " (features + prediction "
              << predict_ms / static_cast<double>(std::max<std::size_t>(1, records.size()))
              << " ms per scan)\n";
}

void run_gp_eval(const GpEvalOptions& o) {
    const io::Dataset ds = io::read_dataset(o.dataset);
    const auto records = io::read_scans_jsonl(o.scans / "scans.jsonl");
    int first = 0, last = static_cast<int>(ds.frames.size());
    if (!o.frames.empty()) std::tie(first, last) = io::parse_frame_range(o.frames, last);
    const int width =
        ds.info.omni ? camera::OmniUnwarper(*ds.info.omni).size().width : ds.info.camera.width;
    scan::RangeErrorStats stats;
    int frames = 0;
    for (const auto& r : records) {
        if (r.frame < first || r.frame >= last) continue;
        if (r.frame >= static_cast<int>(ds.frames.size()))
            throw Error((o.scans / "scans.jsonl").string(), r.line, "frame outside the dataset");
        const auto& rec = ds.frames[static_cast<std::size_t>(r.frame)];
        if (rec.truth.empty())
            throw Error(o.dataset.string(), 0,
                        "frame " + std::to_string(r.frame) + " has no truth");
        const io::ColumnTruth t = io::read_column_truth(ds.resolve(rec.truth), width);
        std::vector<float> per_beam;
        for (int c : r.columns) {
            if (c < 0 || c >= width)
                throw Error((o.scans / "scans.jsonl").string(), r.line, "column outside the image");
            per_beam.push_back(t.floor_range_m[static_cast<std::size_t>(c)]);
        }
        stats.add(r.scan, per_beam, ds.info.range_max_m);
        ++frames;
    }
    if (frames == 0) throw Error((o.scans / "scans.jsonl").string(), 0, "no scans in --frames");
    nlohmann::json j{
        {"frames", frames},
        {"beams", stats.count},
        {"range_m_rmse", stats.rmse()},
        {"range_m_mean", stats.sum_abs / static_cast<double>(std::max(1L, stats.count))},
        {"range_within_1sigma", stats.within1()},
        {"range_within_2sigma", stats.within2()}};
    std::cout << j.dump(2) << "\n";
    if (!o.json.empty()) io::write_file_atomic(o.json, j.dump(2) + "\n");
}

}  // namespace monoscan::cli
