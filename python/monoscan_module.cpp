// The `monoscan` Python module (docs/python.md): the library's scanner, datasets, models,
// evaluation and simulator with numpy arrays in and out. It calls what the command line calls
// (apps/monoscan's make_scanner, run_scan, run_eval), so its scans and metrics are the CLI's.
// Long calls release the GIL; arrays of the wrong dtype or shape raise TypeError / ValueError
// naming the argument.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <tbb/task_arena.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/pose2.hpp"
#include "io/dataset.hpp"
#include "io/frame_data.hpp"
#include "io/pixellaser_model.hpp"
#include "io/world_yaml.hpp"
#include "jobs.hpp"
#include "pipeline/scan_confidence.hpp"
#include "sim/renderer.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace monoscan;

namespace {

template <typename T>
py::array_t<T> to_numpy(const std::vector<T>& v) {
    py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
    if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(T));
    return a;
}

// A copy of an OpenCV image as a numpy array: (rows, cols) or (rows, cols, channels).
template <typename T>
py::array_t<T> image_to_numpy(const cv::Mat& m) {
    std::vector<py::ssize_t> shape = {m.rows, m.cols};
    if (m.channels() > 1) shape.push_back(m.channels());
    py::array_t<T> a(shape);
    const std::size_t row_bytes = static_cast<std::size_t>(m.cols) * m.elemSize();
    auto* out = reinterpret_cast<std::uint8_t*>(a.mutable_data());
    for (int r = 0; r < m.rows; ++r)
        std::memcpy(out + static_cast<std::size_t>(r) * row_bytes, m.ptr(r), row_bytes);
    return a;
}

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

// The BGR image a scanner takes: uint8 of shape (height, width, 3), OpenCV's channel order.
cv::Mat bgr_image(const py::array& image, int width, int height) {
    if (!image.dtype().is(py::dtype::of<std::uint8_t>()))
        throw py::type_error("image: expected dtype uint8, got " +
                             std::string(py::str(image.dtype())));
    const std::string expected = "(" + std::to_string(height) + ", " + std::to_string(width) +
                                 ", 3) (height, width, BGR) for the camera's " +
                                 std::to_string(width) + "x" + std::to_string(height) + " images";
    if (image.ndim() != 3 || image.shape(0) != height || image.shape(1) != width ||
        image.shape(2) != 3)
        throw py::value_error("image: expected shape " + expected + ", got shape " +
                              shape_text(image));
    const auto c = py::array_t<std::uint8_t, py::array::c_style>::ensure(image);
    cv::Mat m(height, width, CV_8UC3);
    std::memcpy(m.data, c.data(), static_cast<std::size_t>(width) * height * 3);
    return m;
}

std::string columns_text(const py::object& columns) {
    if (py::isinstance<py::str>(columns)) return columns.cast<std::string>();
    if (py::isinstance<py::int_>(columns)) return std::to_string(columns.cast<long long>());
    throw py::type_error("columns: expected an int or 'all'");
}

// Runs `f` on at most `threads` threads (0 = all cores) with the GIL released.
template <typename F>
auto without_gil(int threads, F&& f) {
    if (threads < 0) throw py::value_error("threads: must be >= 0 (0 = every core)");
    py::gil_scoped_release release;
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    return arena.execute(f);
}

py::object pose_or_none(const std::optional<Pose2>& p) {
    if (!p) return py::none();
    return py::make_tuple(p->x, p->y, p->theta);
}

py::dict scan_dict(const RangeScan& s, const segment::Boundary& b) {
    py::dict d;
    d["stamp"] = s.stamp;
    d["angle_min"] = s.angle_min;
    d["angle_increment"] = s.angle_increment;
    d["range_min"] = s.range_min;
    d["range_max"] = s.range_max;
    d["ranges"] = to_numpy(s.ranges);
    d["sigmas"] = to_numpy(s.sigmas);
    d["columns"] = to_numpy(b.columns);
    d["boundary"] = to_numpy(b.rows);
    d["raw_boundary"] = to_numpy(b.raw_rows);
    return d;
}

class Dataset {
  public:
    explicit Dataset(const fs::path& root) : d_(io::read_dataset(root)) {}
    const io::Dataset& get() const { return d_; }
    std::size_t size() const { return d_.frames.size(); }
    py::dict frame(std::size_t i) const {
        const io::FrameRecord& f = record(i);
        py::dict d;
        d["index"] = f.index;
        d["stamp"] = f.stamp;
        d["image"] = (d_.root / f.image).string();
        d["odom"] = pose_or_none(f.odom);
        d["gt_pose"] = pose_or_none(f.gt_pose);
        return d;
    }
    py::array_t<std::uint8_t> image(std::size_t i) const {
        const io::FrameRecord& f = record(i);
        cv::Mat m;
        {
            py::gil_scoped_release release;
            m = io::load_frame_image(d_, f);
        }
        return image_to_numpy<std::uint8_t>(m);
    }
    py::dict camera() const {
        const CameraModel& c = d_.info.camera;
        py::dict d;
        d["width"] = c.width;
        d["height"] = c.height;
        d["fx"] = c.fx;
        d["fy"] = c.fy;
        d["cx"] = c.cx;
        d["cy"] = c.cy;
        d["height_m"] = c.mounting.height_m;
        d["pitch_rad"] = c.mounting.pitch_rad;
        return d;
    }

  private:
    const io::FrameRecord& record(std::size_t i) const {
        if (i >= d_.frames.size())
            throw py::index_error("frame " + std::to_string(i) + ": the dataset has " +
                                  std::to_string(d_.frames.size()) + " frames");
        return d_.frames[i];
    }
    io::Dataset d_;
};

class Scanner {
  public:
    Scanner(const fs::path& model, const fs::path& dataset, const py::object& columns)
        : dataset_(io::read_dataset(dataset)) {
        pipeline::PixelLaserModel m = io::load_pixellaser_model(model);
        scanner_ = cli::make_scanner(m, model, dataset_, cli::parse_columns(columns_text(columns)));
        meter_.emplace(m, dataset_.info.camera);  // the confidence `monoscan scan` writes
    }
    py::dict scan(const py::array& image, double stamp) {
        const CameraModel& cam = dataset_.info.camera;
        const cv::Mat bgr = bgr_image(image, cam.width, cam.height);
        std::unique_lock lock(mutex_, std::defer_lock);
        const pipeline::PixelLaserScanner::Result* r = nullptr;
        RangeScan scan;
        double confidence = 0.0;
        {
            py::gil_scoped_release release;
            lock.lock();  // one scanner keeps per-frame buffers: one scan at a time
            r = &scanner_->scan(bgr, stamp);
            confidence = meter_->assess(*scanner_, *r).confidence;
            scan = r->scan;
            // As `monoscan scan`: a degraded frame claims no free space (scan_confidence.hpp).
            pipeline::withhold_unseen_free_space(scan, confidence, meter_->config().min_confidence);
        }
        py::dict d = scan_dict(scan, r->boundary);
        d["confidence"] = confidence;
        return d;
    }
    int width() const { return dataset_.info.camera.width; }
    int height() const { return dataset_.info.camera.height; }

  private:
    io::Dataset dataset_;
    std::unique_ptr<pipeline::PixelLaserScanner> scanner_;
    std::optional<pipeline::ScanConfidenceMeter> meter_;
    std::mutex mutex_;
};

class Renderer {
  public:
    Renderer(const std::string& world, std::uint64_t seed) : seed_(seed) {
        sim::World w = io::load_world(world);
        const CameraModel cam = w.camera;
        const sim::RenderConfig rc = w.render;
        py::gil_scoped_release release;
        renderer_ = std::make_unique<sim::Renderer>(std::move(w), cam, rc);
    }
    py::dict render(double x, double y, double theta, double stamp) const {
        sim::RenderedFrame f;
        {
            py::gil_scoped_release release;
            f = renderer_->render(Pose2(x, y, theta), stamp, seed_, nullptr);
        }
        py::dict d;
        d["image"] = image_to_numpy<std::uint8_t>(f.image);
        d["mask"] = image_to_numpy<std::uint8_t>(cv::Mat(
            f.mask.height, f.mask.width, CV_8UC1, const_cast<std::uint8_t*>(f.mask.data.data())));
        d["depth_mm"] = image_to_numpy<std::uint16_t>(f.depth_mm);
        d["boundary_row"] = to_numpy(f.boundary_row);
        d["floor_range_m"] = to_numpy(f.floor_range_m);
        return d;
    }

  private:
    std::uint64_t seed_;
    std::unique_ptr<sim::Renderer> renderer_;
};

}  // namespace

PYBIND11_MODULE(monoscan, m) {
    m.doc() = "monoscan: range scans from one camera (docs/python.md)";
    py::register_exception<monoscan::Error>(m, "Error", PyExc_RuntimeError);
    py::register_exception<cli::UsageError>(m, "UsageError", PyExc_ValueError);

    py::class_<Dataset>(m, "Dataset", "a dataset folder (docs/dataset-format.md)")
        .def(py::init<const fs::path&>(), py::arg("path"))
        .def("__len__", &Dataset::size)
        .def("frame", &Dataset::frame, py::arg("index"),
             "the frame table's row: index, stamp, image path, odom and gt_pose (x, y, theta) "
             "or None")
        .def("image", &Dataset::image, py::arg("index"),
             "the frame's image as uint8 (height, width, 3), BGR")
        .def_property_readonly("camera", &Dataset::camera)
        .def_property_readonly("name", [](const Dataset& d) { return d.get().info.name; })
        .def_property_readonly("root", [](const Dataset& d) { return d.get().root; })
        .def_property_readonly("range_min",
                               [](const Dataset& d) { return d.get().info.range_min_m; })
        .def_property_readonly("range_max",
                               [](const Dataset& d) { return d.get().info.range_max_m; });
    m.def(
        "read_dataset", [](const fs::path& p) { return Dataset(p); }, py::arg("path"));

    m.def(
        "read_model",
        [](const fs::path& p) {
            const pipeline::PixelLaserModel model = io::load_pixellaser_model(p);
            py::dict d;
            d["dims"] = model.dims;
            d["traversable_samples"] = model.dims ? model.traversable.size() / model.dims : 0;
            d["untraversable_samples"] = model.dims ? model.untraversable.size() / model.dims : 0;
            d["image_width"] = model.image_width;
            d["image_height"] = model.image_height;
            d["patch_size"] = model.config.search.patch_size;
            return d;
        },
        py::arg("path"), "a PixelLaser model file's summary (monoscan train's output)");

    py::class_<Scanner>(m, "Scanner", "PixelLaser scans of one camera's images with a model")
        .def(py::init<const fs::path&, const fs::path&, const py::object&>(), py::arg("model"),
             py::arg("dataset"), py::arg("columns") = py::int_(32),
             "model: from monoscan train; dataset: the folder whose camera and range limits "
             "the images have; columns: beams per scan (int or 'all'), as scan --columns")
        .def(
            "scan", &Scanner::scan, py::arg("image"), py::arg("stamp") = 0.0,
            "a dict: ranges, sigmas (float32, metres), boundary, raw_boundary (image rows, "
            "float32, NaN = none), columns (int32), angle_min, angle_increment, range_min, "
            "range_max, stamp, confidence (0-1; under 0.5 the +inf beams are NaN, as scan writes); "
            "+inf = no obstacle within range, NaN = invalid")
        .def_property_readonly("width", &Scanner::width)
        .def_property_readonly("height", &Scanner::height);

    m.def(
        "scan_dataset",
        [](const fs::path& model, const fs::path& dataset, const fs::path& out,
           const std::string& frames, const py::object& columns, int threads) {
            cli::ScanOptions o;
            o.model = model;
            o.dataset = dataset;
            o.out = out;
            o.frames = frames;
            o.columns = columns_text(columns);
            const cli::ScanReport r = without_gil(threads, [&] {
                fs::create_directories(o.out);
                return cli::run_scan(o, true);
            });
            py::dict d;
            d["frames"] = r.frames;
            d["beams"] = r.beams;
            d["median_ms_per_frame"] = r.median_ms_per_frame;
            return d;
        },
        py::arg("model"), py::arg("dataset"), py::arg("out"), py::arg("frames") = "",
        py::arg("columns") = py::int_(32), py::arg("threads") = 0,
        "monoscan scan: writes out/scans.jsonl and out/scans.carmen");

    m.def(
        "evaluate",
        [](const fs::path& dataset, const fs::path& scans, const std::optional<fs::path>& model,
           const std::string& frames, int threads) {
            cli::EvalOptions o;
            o.dataset = dataset;
            o.scans = scans;
            o.model = model.value_or(fs::path());
            o.frames = frames;
            o.pictures = false;
            // run_eval writes its metrics file; here into a scratch folder, removed after.
            const fs::path tmp = fs::temp_directory_path() /
                                 ("monoscan-eval-" + std::to_string(std::random_device{}()));
            o.json = tmp / "metrics.json";
            std::string text;
            try {
                text = without_gil(threads, [&] {
                    fs::create_directories(tmp);
                    return cli::run_eval(o, true).metrics.dump();
                });
            } catch (...) {
                std::error_code ignored;
                fs::remove_all(tmp, ignored);
                throw;
            }
            std::error_code ignored;
            fs::remove_all(tmp, ignored);
            return py::module_::import("json").attr("loads")(text);
        },
        py::arg("dataset"), py::arg("scans"), py::arg("model") = py::none(), py::arg("frames") = "",
        py::arg("threads") = 0, "monoscan eval --json: the same metrics dict");

    py::class_<Renderer>(m, "Renderer", "the simulator's renderer for one world")
        .def(py::init<const std::string&, std::uint64_t>(), py::arg("world"), py::arg("seed") = 1,
             "world: a built-in name (lab, ...) or a world YAML file")
        .def("render", &Renderer::render, py::arg("x"), py::arg("y"), py::arg("theta"),
             py::arg("stamp") = 0.0,
             "one frame from pose (x, y, theta): image (BGR uint8), mask (uint8: 255 floor, "
             "0 obstacle), depth_mm (uint16), boundary_row, floor_range_m (float32 per column)");
    m.def(
        "render",
        [](const std::string& world, double x, double y, double theta, double stamp,
           std::uint64_t seed) { return Renderer(world, seed).render(x, y, theta, stamp); },
        py::arg("world"), py::arg("x"), py::arg("y"), py::arg("theta"), py::arg("stamp") = 0.0,
        py::arg("seed") = 1, "Renderer(world, seed).render(x, y, theta, stamp)");
}
