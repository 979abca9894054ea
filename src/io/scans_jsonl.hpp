#pragma once
// scans.jsonl exactly as DESIGN.md specifies: one JSON object per frame with `frame`, `stamp`,
// `angle_min`, `angle_increment`, `range_min`, `range_max`, `ranges`, `sigmas`, `columns` and
// `boundary`, and the optional `raw_boundary` and `confidence`. +inf ranges are written as the
// string "inf"; NaN ranges and columns without a boundary as null.

#include <filesystem>
#include <optional>
#include <vector>

#include "core/range_scan.hpp"

namespace monoscan::io {

struct ScanRecord {
    int frame = 0;                ///< index into the dataset's frame table
    RangeScan scan;               ///< scan.stamp is the frame's stamp
    std::vector<int> columns;     ///< image columns used, one per beam
    std::vector<float> boundary;  ///< boundary image row per column; NaN = none
    /// Per beam, the classifier's row before edge snapping (`raw_boundary`, written when not
    /// empty: eval reports the boundary error before snapping from it); NaN = none.
    std::vector<float> raw_boundary;
    /// The scan's confidence in [0, 1] (pipeline/scan_confidence.hpp; `confidence`, written
    /// when set; scans written before it have none).
    std::optional<double> confidence;
    int line = 0;  ///< read_scans_jsonl: the record's line in the file (not written)
};

void write_scans_jsonl(const std::filesystem::path& path, const std::vector<ScanRecord>& scans);
std::vector<ScanRecord> read_scans_jsonl(const std::filesystem::path& path);

}  // namespace monoscan::io
