#pragma once
// The page of `monoscan report`: one static index.html (style and script inline, no network,
// no server) made of a metrics table with the paper's figures beside ours, figures (SVG from
// io/svg_plot), a table of where the error comes from, a frame viewer (a slider and the arrow
// keys step through the frames: boundary over the image, scan from above) and, when given, the
// trajectory over the map. The page reads only files beside it (the frames' images).
//
// Hooks for tests and scripts: the metrics table is `table#metrics`, one row per metric with
// `data-key` (the key of `monoscan eval --json`) and `data-value` (the number, 17 significant
// digits, "null" for none); the frame viewer is `#viewer` with `data-frame` = the frame index
// shown; `#slider` is the range input.

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace monoscan::io {

struct ReportMetric {
    std::string key;    ///< the key in `monoscan eval --json` ("boundary_px_mean")
    std::string label;  ///< "boundary error, mean"
    double value = std::numeric_limits<double>::quiet_NaN();  ///< as in the JSON; NaN = null
    double scale = 1.0;  ///< shown = value * scale (metres shown in cm: 100)
    int digits = 2;      ///< decimals shown
    std::string unit;    ///< of the shown number ("px", "cm", "")
    std::string paper;   ///< the paper's figure as text, "" when it gives none
};

struct ReportFigure {
    std::string title;
    std::string svg;      ///< one <svg> element
    std::string caption;  ///< plain text under it
};

struct ReportTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  ///< plain text cells
};

struct ReportFrame {
    int frame = 0;        ///< index in the dataset's frame table
    double stamp = 0.0;   ///< seconds
    std::string overlay;  ///< <svg>: boundary over the image
    std::string scan;     ///< <svg>: the scan from above
    std::string caption;  ///< plain text ("rays 32, mean |error| 2.1 px")
};

struct ReportContent {
    std::string title;
    std::vector<std::pair<std::string, std::string>> facts;  ///< (name, value) under the title
    std::string paper_name;                                  ///< heading of the paper's column
    std::vector<ReportMetric> metrics;
    std::vector<ReportFigure> histograms;
    ReportTable error_groups;
    std::optional<ReportFigure> error_shares;
    std::vector<ReportFrame> frames;
    std::optional<ReportFigure> trajectory;
    std::vector<std::string> notes;  ///< paragraphs at the end (what is left out, and why)
};

/// The whole index.html as text. Every text is escaped; the SVGs are inserted as given.
std::string html_report_page(const ReportContent& content);

/// The metric's number as the page shows it: value * scale with `digits` decimals, "n/a" for
/// NaN (the browser test compares this against `monoscan eval --json`).
std::string report_metric_text(const ReportMetric& metric);

/// Writes `dir`/index.html atomically (creating `dir`).
void write_html_report(const std::filesystem::path& dir, const ReportContent& content);

}  // namespace monoscan::io
