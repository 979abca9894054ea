#include "pixellaser_jobs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/statistics.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/images.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "io/scans_jsonl.hpp"
#include "io/text.hpp"
#include "segment/mask_boundary.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using nlohmann::json;
using pipeline::PixelLaserModel;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// The feature study prints its best search settings only (the grid has 45).
constexpr std::size_t kSearchRowsShown = 15;

// --features text (FeatureSet::parse) or a usage error naming the option.
features::FeatureSet parse_features_option(const std::string& text) {
    try {
        return features::FeatureSet::parse(text);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--features: ") + e.what());
    }
}

// JSON has no NaN/inf: write them as null.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string frames_csv(const io::Dataset& d) { return (d.root / "frames.csv").string(); }

// The dataset's camera, checked once: a scanner needs floor rows below the horizon.
void check_camera_sees_floor(const io::Dataset& dataset) {
    try {
        dataset.info.camera.validate();
        (void)scan::beam_columns(dataset.info.camera, 8, 20);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "dataset.yaml").string(), 0,
                    std::string("camera: ") + e.what());
    }
}

// ---- patches.jsonl: the classifier's answers on sampled patches (for eval) ----------------

struct PatchRecord {
    int x = 0, y = 0;
    float score = 0;
    bool predicted_traversable = false;
    int sampled_label = -1;  ///< 1 / 0 from the sampler around the true boundary, -1 grid
};

// Patch sampling for evaluation: PixelLaser 2.1's 128 patches around the true boundary when
// the frame has truth, else a regular 16 x 8 grid over the image.
std::vector<pipeline::PatchSample> eval_patches(const FrameTruth& truth, int width, int height,
                                                int patch, int per_group, int frame,
                                                bool& around_truth) {
    around_truth = false;
    if (truth.known) {
        bool any = false;
        for (const float r : truth.columns.boundary_row) any = any || std::isfinite(r);
        around_truth = any;
        if (any)
            return pipeline::sample_training_patches(width, height, truth.columns.boundary_row,
                                                     patch, per_group,
                                                     0x9e3779b9ULL + static_cast<unsigned>(frame));
    }
    std::vector<pipeline::PatchSample> grid;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 16; ++i)
            grid.push_back({(width - patch) * i / 15, (height - patch) * j / 7, false});
    return grid;
}

// The true label of a patch: by the mask (majority of the known pixels; nullopt when fewer
// than half are known), else by the true boundary at the patch's centre column.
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

struct FramePatches {
    int frame = 0;
    int patch_size = 20;
    std::string sampling;
    std::vector<PatchRecord> patches;
    std::vector<float> raw_boundary;  ///< per beam, before edge snapping
};

json to_json(const FramePatches& f) {
    json patches = json::array();
    for (const auto& p : f.patches)
        patches.push_back({p.x, p.y, std::isfinite(p.score) ? json(p.score) : json("inf"),
                           p.predicted_traversable ? 1 : 0, p.sampled_label});
    json raw = json::array();
    for (const float r : f.raw_boundary) raw.push_back(number_or_null(r));
    return {{"frame", f.frame},
            {"patch_size", f.patch_size},
            {"sampling", f.sampling},
            {"fields", {"x", "y", "score", "predicted_traversable", "sampled_label"}},
            {"patches", patches},
            {"raw_boundary", raw}};
}

std::vector<FramePatches> read_patches_jsonl(const fs::path& path) {
    std::vector<FramePatches> out;
    io::LineReader reader(path);
    std::string line;
    while (reader.next(line)) {
        if (io::trim(line).empty()) continue;
        try {
            const json j = json::parse(line);
            FramePatches f;
            f.frame = j.at("frame").get<int>();
            f.patch_size = j.at("patch_size").get<int>();
            f.sampling = j.at("sampling").get<std::string>();
            for (const auto& p : j.at("patches")) {
                PatchRecord r;
                r.x = p.at(0).get<int>();
                r.y = p.at(1).get<int>();
                r.score = p.at(2).is_string() ? std::numeric_limits<float>::infinity()
                                              : p.at(2).get<float>();
                r.predicted_traversable = p.at(3).get<int>() != 0;
                r.sampled_label = p.at(4).get<int>();
                f.patches.push_back(r);
            }
            for (const auto& r : j.at("raw_boundary"))
                f.raw_boundary.push_back(r.is_null() ? kNaN : r.get<float>());
            out.push_back(std::move(f));
        } catch (const json::exception& e) {
            throw Error(path.string(), reader.line_number(),
                        std::string("bad record: ") + e.what());
        }
    }
    return out;
}

// CARMEN FLASER beams run counter-clockwise (angle_increment > 0); image columns run left to
// right, i.e. clockwise. Same beams, reversed order.
RangeScan carmen_order(const RangeScan& scan) {
    if (scan.angle_increment >= 0 || scan.ranges.empty()) return scan;
    RangeScan out = scan;
    out.angle_min = scan.angle_max();
    out.angle_increment = -scan.angle_increment;
    std::reverse(out.ranges.begin(), out.ranges.end());
    std::reverse(out.sigmas.begin(), out.sigmas.end());
    return out;
}

}  // namespace

// ---- ground truth ---------------------------------------------------------------------------

FrameTruth load_frame_truth(const io::Dataset& dataset, const io::FrameRecord& frame) {
    FrameTruth t;
    const CameraModel& cam = dataset.info.camera;
    if (!frame.mask.empty())
        t.mask = io::read_mask(dataset.resolve(frame.mask), cam.width, cam.height);
    if (!frame.truth.empty()) {
        const io::ColumnTruth ct = io::read_column_truth(dataset.resolve(frame.truth), cam.width);
        t.columns.boundary_row = ct.boundary_row;
        t.columns.floor_range_m = ct.floor_range_m;
        t.columns.thin = ct.thin;
        t.known = true;
    } else if (t.mask) {
        t.columns = pipeline::reference_from_mask(*t.mask, cam, dataset.info.range_max_m);
        t.known = true;
    }
    return t;
}

namespace {

// The top of the scanner's search region (it searches from the bottom up to the horizon;
// PixelLaserScanner): where a ray without a boundary claims floor up to, and the rows training
// calibrates its raw offset over.
int search_region_top(const CameraModel& camera) {
    try {
        return std::max(0, scan::beam_columns(camera, 0, 0).horizon_row);
    } catch (const std::invalid_argument&) {
        return 0;  // no horizon in the image: the search runs to the top row
    }
}

}  // namespace

std::vector<pipeline::LabelledFrame> load_labelled_frames(const io::Dataset& dataset, int first,
                                                          int last, bool quiet) {
    std::vector<pipeline::LabelledFrame> frames;
    io::Progress progress("load", static_cast<std::size_t>(last - first), quiet);
    const CameraModel& cam = dataset.info.camera;
    const int search_top_row = search_region_top(cam);
    for (int i = first; i < last; ++i) {
        const auto& rec = dataset.frames[static_cast<std::size_t>(i)];
        FrameTruth truth = load_frame_truth(dataset, rec);
        if (!truth.known)
            throw Error(frames_csv(dataset), i + 2,
                        "frame " + std::to_string(i) + " has no mask or truth to train on");
        pipeline::LabelledFrame f;
        f.bgr = io::read_color_image(dataset.resolve(rec.image), cam.width, cam.height);
        f.boundary_row = std::move(truth.columns.boundary_row);
        f.search_top_row = search_top_row;
        frames.push_back(std::move(f));
        progress.tick();
    }
    return frames;
}

int parse_columns(const std::string& text) {
    if (text == "all") return 0;
    try {
        std::size_t used = 0;
        const int n = std::stoi(text, &used);
        if (used == text.size() && n > 0) return n;
    } catch (const std::exception&) {
    }
    throw UsageError("--columns must be a positive number or 'all', got '" + text + "'");
}

// ---- train ----------------------------------------------------------------------------------

TrainReport run_train(const TrainOptions& o, bool quiet) {
    if (o.method != "knn")
        throw UsageError("--method '" + o.method + "' is not available (available: knn)");
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    pipeline::PixelLaserConfig config;
    config.features = parse_features_option(o.features);
    config.features.hsv_smoothing = o.hsv_smoothing;
    config.knn.neighbors = o.neighbors;
    config.knn.threshold = o.threshold;
    config.search.confirm_patches = o.confirm_patches;
    config.search.snap_radius_px = o.snap_radius_px;
    config.search.snap_edge = segment::parse_snap_edge(o.snap_edge);  // CLI11 checked it
    config.search.thin_min_contrast = o.thin_contrast;
    config.search.side_min_contrast = o.side_contrast;
    config.search.floor_reference_rows = o.floor_rows;
    config.search.beam_edges = o.beam_edges;
    config.search.grow_floor_references = o.grow_references;
    config.augment_gain = o.augment_gain;
    config.augment_keep_noise = o.augment_keep_noise;
    config.scan.range_min_m = dataset.info.range_min_m;
    config.scan.range_max_m = dataset.info.range_max_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const auto frames = load_labelled_frames(dataset, first, last, quiet);
    PixelLaserModel model;
    try {
        model = pipeline::train_pixellaser(frames, config, o.seed);
    } catch (const std::invalid_argument& e) {
        throw Error(frames_csv(dataset), 0,
                    "cannot train on frames " + std::to_string(first) + ":" + std::to_string(last) +
                        ": " + e.what());
    }
    io::write_model_file(
        o.out, to_model_file(model, fs::absolute(o.dataset).lexically_normal().string(),
                             std::to_string(first) + ":" + std::to_string(last), last - first));
    TrainReport r;
    r.frames = last - first;
    r.traversable = model.traversable.size() / static_cast<std::size_t>(model.dims);
    r.untraversable = model.untraversable.size() / static_cast<std::size_t>(model.dims);
    r.file_bytes = fs::file_size(o.out);
    return r;
}

// ---- scan -----------------------------------------------------------------------------------

ScanReport run_scan(const ScanOptions& o, bool quiet) {
    const int columns = parse_columns(o.columns);
    PixelLaserModel model = load_model(o.model);
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    const CameraModel& cam = dataset.info.camera;
    check_camera_sees_floor(dataset);
    if (model.image_width != 0 &&
        (model.image_width != cam.width || model.image_height != cam.height))
        throw Error(o.model.string(), 0,
                    "model was trained on " + std::to_string(model.image_width) + "x" +
                        std::to_string(model.image_height) + " images, the dataset's camera is " +
                        std::to_string(cam.width) + "x" + std::to_string(cam.height));
    model.config.search.columns = columns;
    model.config.scan.range_min_m = dataset.info.range_min_m;
    model.config.scan.range_max_m = dataset.info.range_max_m;
    std::optional<pipeline::PixelLaserScanner> scanner;
    try {
        scanner.emplace(model, cam);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "dataset.yaml").string(), 0, e.what());
    }

    std::vector<io::ScanRecord> records;
    std::vector<FramePatches> patch_records;
    io::CarmenLog log;
    std::vector<double> times_ms;
    io::Progress progress("scan", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        const auto& rec = dataset.frames[static_cast<std::size_t>(i)];
        const cv::Mat bgr = io::read_color_image(dataset.resolve(rec.image), cam.width, cam.height);
        const auto t0 = std::chrono::steady_clock::now();
        const auto& result = scanner->scan(bgr, rec.stamp);
        times_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        io::ScanRecord sr;
        sr.frame = i;
        sr.scan = result.scan;
        sr.scan.stamp = rec.stamp;
        sr.columns = result.boundary.columns;
        sr.boundary = result.boundary.rows;
        records.push_back(sr);

        io::CarmenLaser laser;
        laser.scan = carmen_order(sr.scan);
        const Pose2 pose = rec.gt_pose ? *rec.gt_pose : rec.odom.value_or(Pose2{});
        laser.laser_pose = pose;
        laser.robot_pose = rec.odom.value_or(pose);
        laser.host = "monoscan";
        laser.logger_timestamp = rec.stamp;
        log.lasers.push_back(laser);

        // Patch classification on PixelLaser 2.1's sample of this frame (for eval).
        const FrameTruth truth = load_frame_truth(dataset, rec);
        FramePatches fp;
        fp.frame = i;
        fp.patch_size = model.config.search.patch_size;
        bool around_truth = false;
        const auto samples = eval_patches(truth, cam.width, cam.height, fp.patch_size,
                                          model.config.patches_per_group, i, around_truth);
        fp.sampling = around_truth ? "truth" : "grid";
        for (const auto& s : samples) {
            PatchRecord p;
            p.x = s.x;
            p.y = s.y;
            p.score = static_cast<float>(scanner->patch_score(s.x, s.y));
            p.predicted_traversable = scanner->patch_traversable(s.x, s.y);
            p.sampled_label = around_truth ? (s.traversable ? 1 : 0) : -1;
            fp.patches.push_back(p);
        }
        fp.raw_boundary = result.boundary.raw_rows;
        patch_records.push_back(std::move(fp));
        if (o.pictures) {
            io::write_image_atomic(o.out / "pictures" / io::frame_file_name(i, ".png"),
                                   io::scan_picture(bgr, sr.columns, sr.boundary, sr.scan));
        }
        progress.tick();
    }
    progress.finish();
    const fs::path out = o.out;
    io::write_scans_jsonl(out / "scans.jsonl", records);
    io::write_carmen(out / "scans.carmen", log);
    std::string text;
    for (const auto& f : patch_records) text += to_json(f).dump() + "\n";
    io::write_file_atomic(out / "patches.jsonl", text);

    ScanReport r;
    r.frames = last - first;
    r.beams = records.empty() ? 0 : records.front().scan.size();
    r.median_ms_per_frame = median(times_ms);
    return r;
}

// ---- eval -----------------------------------------------------------------------------------

namespace {
json summary_json(const pipeline::ErrorSummary& s) {
    return {{"count", s.count},
            {"mean", number_or_null(s.mean)},
            {"median", number_or_null(s.median)},
            {"p90", number_or_null(s.p90)},
            {"max", number_or_null(s.max)}};
}

json metrics_json(const pipeline::EvaluationResult& r, const pipeline::EvaluationConfig& config,
                  const io::Dataset& dataset, const fs::path& scans) {
    json j;
    j["dataset"] = dataset.root.string();
    j["scans"] = scans.string();
    j["frames"] = r.frames;
    j["columns"] = r.boundary_px.count;  // rays scored for the boundary error
    j["rays"] = r.rays;
    j["boundary_px_mean"] = number_or_null(r.boundary_px.mean);
    j["boundary_px_median"] = number_or_null(r.boundary_px.median);
    j["boundary_px_raw_mean"] = number_or_null(r.boundary_px_raw.mean);
    j["boundary_px_raw_median"] = number_or_null(r.boundary_px_raw.median);
    j["boundary_px_with_missed_mean"] = number_or_null(r.boundary_px_with_missed.mean);
    j["boundary_px_with_missed_median"] = number_or_null(r.boundary_px_with_missed.median);
    j["missed_row_px"] = config.missed_row_px;
    j["range_m_mean"] = number_or_null(r.range_m.mean);
    j["range_m_median"] = number_or_null(r.range_m.median);
    j["range_beams"] = r.range_m.count;
    j["range_max_m"] = dataset.info.range_max_m;
    j["patch_accuracy"] = number_or_null(r.patch_accuracy);
    j["patches"] = r.patches;
    j["confusion"] = {{r.confusion[0][0], r.confusion[0][1]},
                      {r.confusion[1][0], r.confusion[1][1]}};
    j["confusion_labels"] = {"traversable", "obstacle"};
    j["boundary_missed"] = r.boundary_missed;
    j["boundary_spurious"] = r.boundary_spurious;
    j["range_invalid"] = r.range_invalid;
    j["boundary_px"] = summary_json(r.boundary_px);
    j["boundary_px_raw"] = summary_json(r.boundary_px_raw);
    j["range_m"] = summary_json(r.range_m);
    if (r.thin_rays > 0) {
        j["thin_rays"] = r.thin_rays;
        j["thin_within_10cm"] =
            static_cast<double>(r.thin_rays_within_tol) / static_cast<double>(r.thin_rays);
    }
    // Where the error comes from: each group's share of the summed absolute errors.
    double px_total = 0.0, m_total = 0.0;
    for (const auto& g : r.groups) {
        px_total += g.boundary_px_sum;
        m_total += g.range_m_sum;
    }
    const auto share = [](double part, double total) {
        return total > 0.0 ? json(part / total) : json(nullptr);
    };
    json groups = json::array();
    for (std::size_t k = 0; k < pipeline::kRayGroups; ++k) {
        const auto& g = r.groups[k];
        const auto group = static_cast<pipeline::RayGroup>(k);
        // Missed rays have no boundary error in pixels.
        const json px_share = group == pipeline::RayGroup::kMissed
                                  ? json(nullptr)
                                  : share(g.boundary_px_sum, px_total);
        groups.push_back({{"group", pipeline::ray_group_name(group)},
                          {"rays", g.rays},
                          {"boundary_px_sum", g.boundary_px_sum},
                          {"boundary_px_share", px_share},
                          {"range_beams", g.range_beams},
                          {"range_m_sum", g.range_m_sum},
                          {"range_share", share(g.range_m_sum, m_total)}});
    }
    j["error_groups"] = groups;
    j["error_groups_px"] = {{"near", config.near_px}, {"far", config.far_px}};
    return j;
}

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

double symmetric_limit(const std::vector<float>& errors, double floor_limit) {
    std::vector<float> a;
    for (const float e : errors)
        if (std::isfinite(e)) a.push_back(std::abs(e));
    if (a.empty()) return floor_limit;
    std::sort(a.begin(), a.end());
    const double p98 =
        a[std::min(a.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(a.size())))];
    return std::max(floor_limit, p98);
}

void write_pictures(const pipeline::EvaluationResult& r, const fs::path& dir) {
    io::HistogramStyle px;
    px.bins = 41;
    px.lo = -symmetric_limit(r.boundary_errors_px, 10.0);
    px.hi = -px.lo;
    px.title = "Boundary error per ray (PixelLaser Fig. 5, left)";
    px.xlabel = "found - true boundary row (pixels)";
    px.ylabel = "rays";
    px.notes = {"rays: " + std::to_string(r.boundary_px.count),
                "mean |e|: " + fixed(r.boundary_px.mean, 2) + " px",
                "median |e|: " + fixed(r.boundary_px.median, 2) + " px"};
    io::write_image_atomic(dir / "histogram_boundary_px.png",
                           io::draw_histogram(r.boundary_errors_px, px));
    io::HistogramStyle m = px;
    m.lo = -symmetric_limit(r.range_errors_m, 0.25);
    m.hi = -m.lo;
    m.title = "Range error per beam (PixelLaser Fig. 5, right)";
    m.xlabel = "found - true range (metres)";
    m.ylabel = "beams";
    m.notes = {"beams: " + std::to_string(r.range_m.count),
               "mean |e|: " + fixed(100 * r.range_m.mean, 1) + " cm",
               "median |e|: " + fixed(100 * r.range_m.median, 1) + " cm"};
    io::write_image_atomic(dir / "histogram_range_m.png", io::draw_histogram(r.range_errors_m, m));
}

// The beams of a scan index the truth by image column, so a scan of images of another width
// would be scored against the wrong columns without any error. `monoscan scan` lays its beams
// out with scan::beam_columns, whose first and last beams sit on the rightmost and the leftmost
// of evenly spaced columns whatever the lens: the scan's must sit there on the dataset's images.
void check_beams_fit_the_images(const std::vector<int>& columns, const CameraModel& camera,
                                const std::string& file, int line, const std::string& where) {
    if (columns.empty()) throw Error(file, line, where + "the scan has no beams");
    const std::vector<int> expected =
        scan::beam_columns(camera, static_cast<int>(columns.size()), 0).columns;
    if (columns.front() != expected.front() || columns.back() != expected.back()) {
        throw Error(file, line,
                    where + "its " + std::to_string(columns.size()) + " beams span image columns " +
                        std::to_string(columns.front()) + ".." + std::to_string(columns.back()) +
                        ", but on the dataset's " + std::to_string(camera.width) +
                        "-pixel-wide images they would span " + std::to_string(expected.front()) +
                        ".." + std::to_string(expected.back()) +
                        " (scanned from another dataset or image size?)");
    }
}

}  // namespace

EvalReport run_eval(const EvalOptions& o, bool quiet) {
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    const fs::path scans_path = o.scans / "scans.jsonl";
    if (!fs::exists(scans_path))
        throw Error(scans_path.string(), 0, "no such file (run 'monoscan scan' first)");
    const auto scans = io::read_scans_jsonl(scans_path);
    io::check_scans_match_dataset(o.scans, scans, dataset);
    const fs::path patches_path = o.scans / "patches.jsonl";
    std::vector<FramePatches> patches;
    if (fs::exists(patches_path)) patches = read_patches_jsonl(patches_path);

    EvalReport report;
    report.json_path = o.json.empty() ? o.scans / "metrics.json" : o.json;
    report.picture_dir = o.json.empty() ? o.scans : o.json.parent_path();
    const CameraModel& cam = dataset.info.camera;
    pipeline::EvaluationConfig config;
    config.range_max_m = dataset.info.range_max_m;
    config.missed_row_px = search_region_top(cam);
    pipeline::ScanEvaluator evaluator(config);

    std::size_t selected = 0;
    for (const auto& s : scans) selected += s.frame >= first && s.frame < last;
    io::Progress progress("eval", selected, quiet);
    for (const auto& s : scans) {
        if (s.frame < first || s.frame >= last) continue;
        const std::string where = "frame " + std::to_string(s.frame) + ": ";
        if (s.frame < 0 || s.frame >= static_cast<int>(dataset.frames.size()))
            throw Error(scans_path.string(), s.line, where + "not in the dataset");
        check_beams_fit_the_images(s.columns, cam, scans_path.string(), s.line, where);
        const auto& rec = dataset.frames[static_cast<std::size_t>(s.frame)];
        io::check_scan_is_of_frame(s, rec, scans_path.string(),
                                   (o.dataset / "frames.csv").string());
        const FrameTruth truth = load_frame_truth(dataset, rec);
        if (!truth.known) {
            progress.tick();
            continue;
        }
        const FramePatches* fp = nullptr;
        for (const auto& p : patches)
            if (p.frame == s.frame) fp = &p;
        std::vector<float> raw;
        if (fp && fp->raw_boundary.size() == s.columns.size()) raw = fp->raw_boundary;
        try {
            evaluator.add_frame({s.columns, s.boundary, raw, s.scan.ranges,
                                 truth.columns.boundary_row, truth.columns.floor_range_m,
                                 truth.columns.thin});
        } catch (const std::invalid_argument& e) {
            throw Error(scans_path.string(), 0,
                        "frame " + std::to_string(s.frame) + ": " + e.what());
        }
        std::vector<pipeline::PatchOutcome> outcomes;
        std::vector<cv::Rect> wrong;
        if (fp)
            for (const auto& p : fp->patches) {
                const auto label = true_patch_label(truth, p.x, p.y, fp->patch_size);
                if (!label) continue;
                outcomes.push_back({*label, p.predicted_traversable});
                if (*label != p.predicted_traversable)
                    wrong.emplace_back(p.x, p.y, fp->patch_size, fp->patch_size);
            }
        evaluator.add_patches(outcomes);
        if (o.pictures) {
            const cv::Mat image =
                io::read_color_image(dataset.resolve(rec.image), cam.width, cam.height);
            std::vector<int> all_columns(static_cast<std::size_t>(cam.width));
            for (int c = 0; c < cam.width; ++c) all_columns[static_cast<std::size_t>(c)] = c;
            cv::Mat tinted = image.clone();
            for (const auto& rect : wrong)
                io::tint_rect(tinted, rect, cv::Scalar(255, 0, 255), 0.45);
            cv::Mat overlay = io::overlay_boundary(tinted, all_columns, truth.columns.boundary_row,
                                                   s.columns, s.boundary);
            if (!wrong.empty())
                io::draw_legend(overlay, {{cv::Scalar(0, 200, 0), "true boundary"},
                                          {cv::Scalar(0, 0, 255), "found boundary"},
                                          {cv::Scalar(255, 0, 255), "misclassified patch"}});
            io::write_image_atomic(
                report.picture_dir / "overlays" / io::frame_file_name(s.frame, ".png"), overlay);
        }
        progress.tick();
    }
    progress.finish();
    report.result = evaluator.result();
    if (report.result.frames == 0)
        throw Error(scans_path.string(), 0,
                    "no scanned frame in the selection has ground truth (for frames "
                    "without it, scan --pictures shows what was found)");
    report.metrics = metrics_json(report.result, config, dataset, o.scans);
    io::write_file_atomic(report.json_path, report.metrics.dump(2) + "\n");
    if (o.pictures) write_pictures(report.result, report.picture_dir);
    return report;
}

namespace {
// "error by ray group": each group's rays and share of the summed boundary and range errors.
void print_error_groups(std::ostream& out, const json& m) {
    if (!m.contains("error_groups")) return;
    const std::string near = fixed(m.at("error_groups_px").at("near").get<double>(), 0);
    const std::string far = fixed(m.at("error_groups_px").at("far").get<double>(), 0);
    const auto label = [&](const std::string& group) -> std::string {
        if (group == "within") return "within " + near + " px";
        if (group == "near") return near + "-" + far + " px";
        if (group == "short_stop") return "stopped > " + far + " px short";
        if (group == "run_past") return "ran > " + far + " px past";
        if (group == "thin") return "thin legs";
        return "no boundary found";
    };
    const auto percent = [](const json& v) {
        return v.is_null() ? std::string("  -") : fixed(100 * v.get<double>(), 0) + " %";
    };
    out << "error by ray group     rays    share of boundary / range error\n";
    for (const json& g : m.at("error_groups")) {
        out << "  " << std::left << std::setw(21) << label(g.at("group").get<std::string>())
            << std::right << std::setw(6) << g.at("rays").get<std::size_t>() << "    "
            << std::setw(5) << percent(g.at("boundary_px_share")) << " / " << std::setw(5)
            << percent(g.at("range_share")) << "\n";
    }
}
}  // namespace

void print_metrics(std::ostream& out, const json& m) {
    const auto num = [&](const char* key, double scale, int digits) {
        const json& v = m.at(key);
        return v.is_null() ? std::string("n/a") : fixed(v.get<double>() * scale, digits);
    };
    out << "frames                 " << m.at("frames") << "\n"
        << "rays scored            " << m.at("columns") << " (missed " << m.at("boundary_missed")
        << ", spurious " << m.at("boundary_spurious") << ")\n"
        << "boundary error px      mean " << num("boundary_px_mean", 1, 2) << "  median "
        << num("boundary_px_median", 1, 2) << "  (before snapping: mean "
        << num("boundary_px_raw_mean", 1, 2) << ", median " << num("boundary_px_raw_median", 1, 2)
        << ")\n";
    if (m.contains("boundary_px_with_missed_mean"))
        out << "  with missed rays     mean " << num("boundary_px_with_missed_mean", 1, 2)
            << "  median " << num("boundary_px_with_missed_median", 1, 2)
            << "  (a missed boundary scored at the horizon, row "
            << fixed(m.at("missed_row_px").get<double>(), 0) << ")\n";
    out << "range error cm         mean " << num("range_m_mean", 100, 1) << "  median "
        << num("range_m_median", 100, 1) << "  over " << m.at("range_beams")
        << " beams within range_max " << m.at("range_max_m") << " m\n"
        << "patch accuracy         " << num("patch_accuracy", 100, 1) << " % of " << m.at("patches")
        << " patches\n";
    const auto& c = m.at("confusion");
    out << "confusion (rows true)  trav->trav " << c[0][0] << "  trav->obst " << c[0][1]
        << "  obst->trav " << c[1][0] << "  obst->obst " << c[1][1] << "\n";
    if (m.contains("thin_within_10cm"))
        out << "thin rays within 10 cm " << num("thin_within_10cm", 100, 1) << " % of "
            << m.at("thin_rays") << "\n";
    print_error_groups(out, m);
}

// ---- features -------------------------------------------------------------------------------

pipeline::FeatureStudy run_feature_study(const FeatureStudyOptions& o, bool quiet) {
    const std::vector<features::Feature> given = o.features.empty()
                                                     ? std::vector<features::Feature>{}
                                                     : parse_features_option(o.features).features;
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const int n = static_cast<int>(dataset.frames.size());
    if (n < 2 && (o.frames.empty() || o.test_frames.empty()))
        throw Error(frames_csv(dataset), 0, "the feature study needs at least 2 frames");
    const auto train =
        o.frames.empty() ? std::pair<int, int>{0, n / 2} : io::parse_frame_range(o.frames, n);
    std::pair<int, int> test;
    if (!o.test_frames.empty())
        test = io::parse_frame_range(o.test_frames, n);
    else if (train.second < n)
        test = {train.second, n};
    else if (train.first > 0)
        test = {0, train.first};
    else
        throw UsageError("--frames covers every frame: give --test-frames");
    const auto train_frames = load_labelled_frames(dataset, train.first, train.second, quiet);
    const auto test_frames = load_labelled_frames(dataset, test.first, test.second, quiet);
    pipeline::PixelLaserConfig config;
    config.features.hsv_smoothing = o.hsv_smoothing;
    // One tick per candidate set's search study, on each side of the augmentation choice.
    io::Progress progress("feature study",
                          (o.augment_gain == 1.0 ? 1 : 2) * pipeline::FeatureStudy::kForwardStarts,
                          quiet);
    try {
        pipeline::FeatureStudy study = pipeline::feature_study_choosing_augmentation(
            train_frames, test_frames, config, o.augment_gain, o.seed, given,
            [&progress] { progress.tick(); });
        study.floor_reference_rows = o.floor_rows;
        study.beam_edges = o.beam_edges;
        study.grow_floor_references = o.grow_references;
        return study;
    } catch (const std::invalid_argument& e) {
        throw Error(frames_csv(dataset), 0, std::string("feature study: ") + e.what());
    }
}

void print_feature_study(std::ostream& out, const pipeline::FeatureStudy& study) {
    out << "PixelLaser 2.2 feature study: " << study.train_patches << " training patches, "
        << study.test_patches << " test patches; hue, saturation and value "
        << (study.hsv_smoothing > 1 ? "after a " + std::to_string(study.hsv_smoothing) + "x" +
                                          std::to_string(study.hsv_smoothing) + " smoothing"
                                    : std::string("per pixel"))
        << "\n\n";
    const auto table = [&](const char* title, const std::vector<pipeline::FeatureScore>& rows) {
        out << title << "\n    AUC   accuracy  feature(s)\n";
        for (const auto& r : rows) {
            out << "  " << fixed(r.auc, 4) << "  " << std::setw(6) << fixed(100 * r.accuracy, 1)
                << " %  ";
            for (std::size_t i = 0; i < r.features.size(); ++i)
                out << (i ? " + " : "") << features::feature_name(r.features[i]);
            out << "\n";
        }
        out << "\n";
    };
    out << "AUC: the chance that a floor patch scores above an obstacle patch (ranks the sets);\n"
           "accuracy: patches classified right at the paper's threshold, 0.8 (its measure)\n\n";
    table("Single features, best first", study.singles);
    table("Pairs, best first", study.pairs);
    table(
        "Forward selection from the best pair (each row adds the feature that raises the AUC "
        "most)",
        study.forward);
    if (!study.candidates.empty()) {
        out << "The sets chosen between: where the forward selection from each of the "
            << pipeline::FeatureStudy::kForwardStarts
            << " best pairs ends,\nscored by their best search setting's error on the test "
               "frames and back (two-fold, px;\nthe table below); * = suggested\n";
        for (std::size_t c = 0; c < study.candidates.size(); ++c) {
            const auto& r = study.candidates[c];
            out << (c == study.chosen_candidate ? "  * " : "    ") << std::setw(6)
                << fixed(r.search_error_px, 2) << "  ";
            for (std::size_t i = 0; i < r.features.size(); ++i)
                out << (i ? " + " : "") << features::feature_name(r.features[i]);
            out << "\n";
        }
        out << "\n";
    }
    const std::string suggestion = suggested_features(study);
    if (!study.search.empty()) {
        out << "Where a column's search stops and how far it snaps (train --confirm, --threshold,\n"
               "--thin-contrast, --side-contrast, --snap-radius), with "
            << suggestion
            << ":\n  searches of the test frames and back (two-fold), best first; mean boundary "
               "error\n  per ray, a missed boundary counted at the top row; thin, side 0 = off\n"
               "  error px  missed  spurious  confirm  threshold  thin  side  snap px\n";
        const std::size_t shown = std::min<std::size_t>(study.search.size(), kSearchRowsShown);
        for (std::size_t i = 0; i < shown; ++i) {
            const auto& r = study.search[i];
            out << "  " << std::setw(8) << fixed(r.mean_error_px, 2) << "  " << std::setw(6)
                << r.missed << "  " << std::setw(8) << r.spurious << "  " << std::setw(7)
                << r.confirm_patches << "  " << std::setw(9) << fixed(r.threshold, 2) << "  "
                << std::setw(4) << fixed(r.thin_min_contrast, 0) << "  " << std::setw(4)
                << fixed(r.side_min_contrast, 0) << "  " << std::setw(7) << r.snap_radius_px
                << "\n";
        }
        if (shown < study.search.size())
            out << "  (" << study.search.size() - shown << " more settings not shown)\n";
        out << "  (" << study.search.front().rays << " rays with a true boundary)\n\n";
    }
    if (!study.augment_scores.empty()) {
        out << "Brightness augmentation (train --augment-gain; the best setting's error, the study "
               "run each way):\n ";
        for (const auto& a : study.augment_scores) {
            out << (&a == &study.augment_scores.front() ? " " : ", ")
                << (a.gain == 1.0 ? std::string("off") : io::format_number(a.gain)) << " "
                << fixed(a.search_error_px, 2) << " px";
        }
        out << "; the tables above are "
            << (study.augment_gain == 1.0 ? std::string("without it")
                                          : "with " + io::format_number(study.augment_gain))
            << "\n\n";
    }
    if (!suggestion.empty()) {
        out << (study.given.empty() ? "To train on the suggested set" : "To train on the given set")
            << ": monoscan train --features " << suggestion;
        if (!study.search.empty()) {
            const auto& best = study.search.front();
            out << " --confirm " << best.confirm_patches << " --threshold "
                << fixed(best.threshold, 2) << " --snap-radius " << best.snap_radius_px;
            if (best.thin_min_contrast > 0.0)
                out << " --thin-contrast " << io::format_number(best.thin_min_contrast);
            if (best.side_min_contrast > 0.0)
                out << " --side-contrast " << io::format_number(best.side_min_contrast);
            if (study.floor_reference_rows > 0)
                out << " --floor-rows " << study.floor_reference_rows;
            if (study.beam_edges) out << " --beam-edges";
            if (study.grow_floor_references) out << " --grow-references";
        }
        if (study.hsv_smoothing != features::FeatureSet{}.hsv_smoothing)
            out << " --hsv-smoothing " << study.hsv_smoothing;
        if (study.augment_gain != pipeline::PixelLaserConfig{}.augment_gain)
            out << " --augment-gain " << io::format_number(study.augment_gain);
        out << " ...\n";
    }
}

std::string suggested_features(const pipeline::FeatureStudy& study) {
    const auto set = study.suggested_features();
    std::string text;
    for (std::size_t i = 0; i < set.size(); ++i)
        text += (i ? "," : "") + std::string(features::feature_name(set[i]));
    return text;
}

}  // namespace monoscan::cli
