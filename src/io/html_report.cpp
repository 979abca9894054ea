#include "io/html_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/svg_plot.hpp"

namespace monoscan::io {
namespace {

const char* const kReportStyle = R"(
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1180px; color: #222; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 18px; margin-top: 28px; }
table { border-collapse: collapse; } td, th { padding: 3px 10px; border-bottom: 1px solid #ddd; }
th { text-align: left; background: #f3f3f3; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
.facts td { border: none; padding: 1px 10px 1px 0; color: #555; }
figure { display: inline-block; margin: 8px 16px 8px 0; vertical-align: top; }
figcaption { color: #555; max-width: 640px; }
svg { max-width: 100%; height: auto; }
#viewer .pair { display: flex; gap: 12px; align-items: flex-start; flex-wrap: wrap; }
#viewer .pair > div { flex: 1 1 0; min-width: 280px; }
#viewer .pair svg { width: 100%; }
#controls { display: flex; gap: 12px; align-items: center; margin: 8px 0; }
#slider { flex: 1; } #frame-label { min-width: 260px; font-variant-numeric: tabular-nums; }
.note { color: #555; max-width: 900px; }
)";

// The frame viewer: one .frame element per frame, all hidden but the current one; the slider,
// the buttons and the arrow keys (Home / End too) choose it.
const char* const kReportScript = R"(
(function () {
  const frames = Array.from(document.querySelectorAll('#viewer .frame'));
  const slider = document.getElementById('slider');
  const label = document.getElementById('frame-label');
  const viewer = document.getElementById('viewer');
  if (!frames.length) return;
  let current = -1;
  function show(k) {
    k = Math.max(0, Math.min(frames.length - 1, k));
    if (k === current) return;
    if (current >= 0) frames[current].hidden = true;
    frames[k].hidden = false;
    current = k;
    slider.value = String(k);
    const f = frames[k].dataset;
    viewer.dataset.frame = f.frame;
    label.textContent = 'frame ' + f.frame + ' (stamp ' + f.stamp + ' s), ' + (k + 1) + ' of ' + frames.length;
  }
  slider.max = String(frames.length - 1);
  slider.addEventListener('input', () => show(Number(slider.value)));
  document.getElementById('prev').addEventListener('click', () => show(current - 1));
  document.getElementById('next').addEventListener('click', () => show(current + 1));
  document.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
    const step = { ArrowLeft: -1, ArrowRight: 1, PageUp: -10, PageDown: 10 }[e.key];
    if (step !== undefined) { show(current + step); e.preventDefault(); }
    else if (e.key === 'Home') { show(0); e.preventDefault(); }
    else if (e.key === 'End') { show(frames.length - 1); e.preventDefault(); }
  });
  show(0);
})();
)";

std::string report_full_precision(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void report_figure(std::ostringstream& s, const ReportFigure& f) {
    s << "<figure><figcaption><b>" << xml_escape(f.title) << "</b></figcaption>" << f.svg;
    if (!f.caption.empty()) s << "<figcaption>" << xml_escape(f.caption) << "</figcaption>";
    s << "</figure>\n";
}

void report_table(std::ostringstream& s, const ReportTable& t, const std::string& id) {
    s << "<table id=\"" << id << "\"><tr>";
    for (const auto& h : t.header) s << "<th>" << xml_escape(h) << "</th>";
    s << "</tr>\n";
    for (const auto& row : t.rows) {
        s << "<tr>";
        for (std::size_t i = 0; i < row.size(); ++i)
            s << (i ? "<td class=\"num\">" : "<td>") << xml_escape(row[i]) << "</td>";
        s << "</tr>\n";
    }
    s << "</table>\n";
}

}  // namespace

std::string report_metric_text(const ReportMetric& m) {
    if (!std::isfinite(m.value)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", m.digits, m.value * m.scale);
    return buf;
}

std::string html_report_page(const ReportContent& c) {
    std::ostringstream s;
    s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><link rel=\"icon\" "
         "href=\"data:,\">"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      << "<title>" << xml_escape(c.title) << "</title><style>" << kReportStyle
      << "</style></head>\n"
      << "<body>\n<h1>" << xml_escape(c.title) << "</h1>\n<table class=\"facts\">";
    for (const auto& [name, value] : c.facts)
        s << "<tr><td>" << xml_escape(name) << "</td><td>" << xml_escape(value) << "</td></tr>";
    s << "</table>\n";

    s << "<h2>Metrics</h2>\n<table id=\"metrics\"><tr><th>metric</th><th>this run</th><th>"
      << xml_escape(c.paper_name) << "</th></tr>\n";
    for (const auto& m : c.metrics) {
        const std::string unit = m.unit.empty() ? "" : " " + m.unit;
        s << "<tr data-key=\"" << xml_escape(m.key) << "\" data-value=\""
          << report_full_precision(m.value) << "\" data-scale=\"" << report_full_precision(m.scale)
          << "\" data-digits=\"" << m.digits << "\"><td>" << xml_escape(m.label)
          << "</td><td class=\"num ours\">" << xml_escape(report_metric_text(m) + unit)
          << "</td><td class=\"num paper\">" << xml_escape(m.paper.empty() ? "-" : m.paper)
          << "</td></tr>\n";
    }
    s << "</table>\n";

    if (!c.histograms.empty()) {
        s << "<h2>Error histograms</h2>\n";
        for (const auto& f : c.histograms) report_figure(s, f);
    }
    if (!c.error_groups.rows.empty()) {
        s << "<h2>Where the error comes from</h2>\n";
        report_table(s, c.error_groups, "error-groups");
        if (c.error_shares) report_figure(s, *c.error_shares);
    }
    if (!c.frames.empty()) {
        s << "<h2>Frames</h2>\n<p class=\"note\">Left: the found boundary (red) and the true one "
             "(green) over the image. Right: the scan from above (robot at the bottom, forward "
             "up). Step with the slider or the arrow keys (PageUp / PageDown: 10 frames).</p>\n"
          << "<div id=\"controls\"><button id=\"prev\">&larr;</button>"
          << "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" "
             "aria-label=\"frame\"><button id=\"next\">&rarr;</button>"
          << "<span id=\"frame-label\"></span></div>\n<div id=\"viewer\" data-frame=\"\">\n";
        for (const auto& f : c.frames) {
            char stamp[32];
            std::snprintf(stamp, sizeof stamp, "%.3f", f.stamp);
            s << "<div class=\"frame\" hidden data-frame=\"" << f.frame << "\" data-stamp=\""
              << stamp << "\"><div class=\"pair\"><div>" << f.overlay << "</div><div>" << f.scan
              << "</div></div><p class=\"note\">frame " << f.frame << ", stamp " << stamp << " s. "
              << xml_escape(f.caption) << "</p></div>\n";
        }
        s << "</div>\n";
    }
    if (c.trajectory) {
        s << "<h2>Map and trajectory</h2>\n";
        report_figure(s, *c.trajectory);
    }
    if (!c.notes.empty()) {
        s << "<h2>Notes</h2>\n";
        for (const auto& n : c.notes) s << "<p class=\"note\">" << xml_escape(n) << "</p>\n";
    }
    s << "<script>" << kReportScript << "</script>\n</body></html>\n";
    return s.str();
}

void write_html_report(const std::filesystem::path& dir, const ReportContent& content) {
    write_file_atomic(dir / "index.html", html_report_page(content));
}

}  // namespace monoscan::io
