#include "import_common.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"
#include "importers.hpp"
#include "io/atomic_file.hpp"
#include "io/images.hpp"
#include "pipeline/evaluation.hpp"

namespace monoscan::cli::import_detail {
namespace fs = std::filesystem;

namespace {
// The time in a file name: its whole stem a number.
std::optional<double> stamp_of(const fs::path& file) {
    const std::string stem = file.stem().string();
    double t = 0;
    const auto [end, ec] = std::from_chars(stem.data(), stem.data() + stem.size(), t);
    if (stem.empty() || ec != std::errc() || end != stem.data() + stem.size() || !std::isfinite(t))
        return std::nullopt;
    return t;
}
}  // namespace

CameraMounting median_mounting(const std::vector<CameraMounting>& mountings, CameraMounting base) {
    std::vector<double> h, p, r;
    for (const auto& m : mountings) {
        h.push_back(m.height_m);
        p.push_back(m.pitch_rad);
        r.push_back(m.roll_rad);
    }
    base.height_m = median(h);
    base.pitch_rad = median(p);
    base.roll_rad = median(r);
    return base;
}

std::pair<std::vector<fs::path>, std::vector<fs::path>> paired(const std::string& a,
                                                               const std::string& b) {
    auto first = expand_glob(a);
    auto second = expand_glob(b);
    if (first.size() != second.size())
        throw Error(b, 0,
                    "matches " + std::to_string(second.size()) + " files but '" + a + "' matches " +
                        std::to_string(first.size()));
    return {std::move(first), std::move(second)};
}

std::pair<std::vector<fs::path>, std::vector<fs::path>> paired_if_given(const std::string& a,
                                                                        const std::string& b) {
    if (b.empty()) return {expand_glob(a), {}};
    return paired(a, b);
}

std::optional<NamedTimes> named_times(const std::vector<fs::path>& files) {
    NamedTimes n;
    for (const auto& f : files) {
        const auto t = stamp_of(f);
        if (!t) return std::nullopt;
        n.times.push_back(*t);
    }
    n.order.resize(files.size());
    std::iota(n.order.begin(), n.order.end(), std::size_t{0});
    std::stable_sort(n.order.begin(), n.order.end(),
                     [&](std::size_t a, std::size_t b) { return n.times[a] < n.times[b]; });
    return n;
}

io::Dataset new_dataset(const io::StagedDataset& staged, const std::string& source,
                        const CameraModel& cam, double range_max_m) {
    io::Dataset d;
    d.root = staged.path();
    d.info.name = staged.target().filename().string();
    d.info.source = source;
    d.info.camera = cam;
    d.info.range_max_m = range_max_m;
    return d;
}

void fill_unknown_bottom_rim(Mask& m) {
    for (int c = 0; c < m.width; ++c) {
        int r = m.height - 1;
        while (r >= 0 && m.at(r, c) == Mask::kUnknown) --r;
        if (r < 0 || m.at(r, c) != Mask::kTraversable) continue;
        for (int k = r + 1; k < m.height; ++k) m.at(k, c) = Mask::kTraversable;
    }
}

io::FrameRecord write_frame_image(io::Dataset& d, const cv::Mat& bgr, int i) {
    io::FrameRecord rec;
    rec.index = i;
    rec.stamp = i;
    rec.image = "images/" + io::frame_file_name(i, ".png");
    io::write_image_atomic(d.resolve(rec.image), bgr);
    return rec;
}

void write_labels(io::Dataset& d, io::FrameRecord& rec, const Mask& mask, const CameraModel& cam,
                  int i) {
    rec.mask = "masks/" + io::frame_file_name(i, ".png");
    io::write_mask(d.resolve(rec.mask), mask);
    const pipeline::ColumnReference ref =
        pipeline::reference_from_mask(mask, cam, d.info.range_max_m);
    rec.truth = "truth/" + io::frame_file_name(i, ".csv");
    io::write_column_truth(d.resolve(rec.truth), {ref.boundary_row, ref.floor_range_m});
}

std::string mask_shares(const Mask& m, const char* floor, const char* obstacle,
                        const char* unknown) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1);
    const auto share = [&](const char* name, std::uint8_t value) {
        const auto n = std::count(m.data.begin(), m.data.end(), value);
        s << name << " " << 100.0 * static_cast<double>(n) / static_cast<double>(m.data.size())
          << "%";
    };
    share(floor, Mask::kTraversable);
    s << ", ";
    share(obstacle, Mask::kObstacle);
    s << ", ";
    share(unknown, Mask::kUnknown);
    return s.str();
}

std::string mounting_text(const CameraMounting& m) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "height " << m.height_m << " m, pitch "
      << std::setprecision(2) << m.pitch_rad / kDeg << " deg, roll " << m.roll_rad / kDeg << " deg";
    return s.str();
}
}  // namespace monoscan::cli::import_detail
