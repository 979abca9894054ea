#include "io/scans_jsonl.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A float as the double with the shortest decimal that reads back to it, so that nlohmann
// writes "0.1" rather than float(0.1)'s 17-digit double expansion.
double shortest(float value) {
    double out = 0.0;
    parse_double(format_number(value), out);
    return out;
}

// NaN -> null, +inf -> "inf" (JSON has no infinity), numbers as they are.
json beam_value(float value, const char* what, std::size_t i) {
    if (std::isnan(value)) return nullptr;
    if (value == INFINITY) return "inf";
    if (std::isinf(value))
        throw std::invalid_argument(std::string("write_scans_jsonl: ") + what + "[" +
                                    std::to_string(i) + "] is -inf");
    return shortest(value);
}

void check_record(const ScanRecord& r) {
    const auto fail = [&](const std::string& why) {
        throw std::invalid_argument("write_scans_jsonl: frame " + std::to_string(r.frame) + ": " +
                                    why);
    };
    if (r.frame < 0) fail("negative frame index");
    if (!r.scan.sigmas.empty() && r.scan.sigmas.size() != r.scan.ranges.size())
        fail("sigmas and ranges differ in length");
    if (r.columns.size() != r.boundary.size()) fail("columns and boundary differ in length");
    if (!r.raw_boundary.empty() && r.raw_boundary.size() != r.boundary.size())
        fail("raw_boundary and boundary differ in length");
    if (!r.columns.empty() && r.columns.size() != r.scan.ranges.size())
        fail("columns must list one image column per beam");
    if (r.confidence && !(*r.confidence >= 0.0 && *r.confidence <= 1.0))
        fail("confidence must be in [0, 1]");
    for (double v : {r.scan.stamp, r.scan.angle_min, r.scan.angle_increment, r.scan.range_min,
                     r.scan.range_max})
        if (!std::isfinite(v)) fail("scan fields must be finite");
}

// ---- reading ------------------------------------------------------------------------------

struct Where {
    const std::string& file;
    int line;
};

[[noreturn]] void bad(const Where& at, const std::string& why) {
    throw Error(at.file, at.line, why);
}

const json& field(const json& object, const char* key, const Where& at) {
    const auto it = object.find(key);
    if (it == object.end()) bad(at, std::string("missing field '") + key + "'");
    return *it;
}

double finite_number(const json& value, const std::string& what, const Where& at) {
    if (!value.is_number()) bad(at, what + ": expected a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) bad(at, what + ": not a finite number");
    return v;
}

// A beam value: a number, "inf" (+infinity) or null (NaN).
float beam(const json& value, const std::string& what, const Where& at) {
    if (value.is_null()) return NAN;
    if (value.is_string()) {
        if (value.get<std::string>() == "inf") return INFINITY;
        bad(at, what + ": expected a number, \"inf\" or null");
    }
    return static_cast<float>(finite_number(value, what, at));
}

const json& array_field(const json& object, const char* key, const Where& at) {
    const json& value = field(object, key, at);
    if (!value.is_array()) bad(at, std::string(key) + ": expected an array");
    return value;
}

ScanRecord parse_record(const json& object, const Where& at) {
    static const std::set<std::string> known{
        "frame",  "stamp",  "angle_min", "angle_increment", "range_min",    "range_max",
        "ranges", "sigmas", "columns",   "boundary",        "raw_boundary", "confidence"};
    if (!object.is_object()) bad(at, "expected a JSON object");
    for (const auto& item : object.items())
        if (known.count(item.key()) == 0) bad(at, "unknown field '" + item.key() + "'");

    ScanRecord r;
    const json& frame = field(object, "frame", at);
    if (!frame.is_number_integer() || frame.get<long long>() < 0)
        bad(at, "frame: expected a frame index (integer >= 0)");
    r.frame = static_cast<int>(frame.get<long long>());
    RangeScan& s = r.scan;
    s.stamp = finite_number(field(object, "stamp", at), "stamp", at);
    s.angle_min = finite_number(field(object, "angle_min", at), "angle_min", at);
    s.angle_increment = finite_number(field(object, "angle_increment", at), "angle_increment", at);
    s.range_min = finite_number(field(object, "range_min", at), "range_min", at);
    s.range_max = finite_number(field(object, "range_max", at), "range_max", at);
    if (s.range_min < 0 || s.range_max <= s.range_min)
        bad(at, "range_min/range_max: need 0 <= range_min < range_max");

    const json& ranges = array_field(object, "ranges", at);
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        const float v = beam(ranges[i], "ranges[" + std::to_string(i) + "]", at);
        if (v < 0) bad(at, "ranges[" + std::to_string(i) + "]: negative range");
        s.ranges.push_back(v);
    }
    const json& sigmas = array_field(object, "sigmas", at);
    if (!sigmas.empty() && sigmas.size() != ranges.size())
        bad(at, "sigmas has " + std::to_string(sigmas.size()) + " values, ranges " +
                    std::to_string(ranges.size()));
    for (std::size_t i = 0; i < sigmas.size(); ++i) {
        const float v = beam(sigmas[i], "sigmas[" + std::to_string(i) + "]", at);
        if (v < 0) bad(at, "sigmas[" + std::to_string(i) + "]: negative");
        s.sigmas.push_back(v);
    }
    const json& columns = array_field(object, "columns", at);
    for (const json& c : columns) {
        if (!c.is_number_integer() || c.get<long long>() < 0)
            bad(at, "columns: expected image columns (integers >= 0)");
        r.columns.push_back(static_cast<int>(c.get<long long>()));
    }
    const json& boundary = array_field(object, "boundary", at);
    if (boundary.size() != columns.size())
        bad(at, "boundary has " + std::to_string(boundary.size()) + " values, columns " +
                    std::to_string(columns.size()));
    if (!columns.empty() && columns.size() != ranges.size())
        bad(at, "columns has " + std::to_string(columns.size()) + " values, ranges " +
                    std::to_string(ranges.size()) + " (one column per beam)");
    const auto rows = [&](const json& values, const char* key, std::vector<float>& out) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (values[i].is_null()) {
                out.push_back(NAN);
            } else {
                out.push_back(static_cast<float>(finite_number(
                    values[i], std::string(key) + "[" + std::to_string(i) + "]", at)));
            }
        }
    };
    rows(boundary, "boundary", r.boundary);
    if (object.contains("raw_boundary")) {
        const json& raw = array_field(object, "raw_boundary", at);
        if (raw.size() != boundary.size())
            bad(at, "raw_boundary has " + std::to_string(raw.size()) + " values, boundary " +
                        std::to_string(boundary.size()));
        rows(raw, "raw_boundary", r.raw_boundary);
    }
    if (object.contains("confidence")) {
        const double c = finite_number(object.at("confidence"), "confidence", at);
        if (c < 0.0 || c > 1.0) bad(at, "confidence: must be in [0, 1]");
        r.confidence = c;
    }
    return r;
}

}  // namespace

void write_scans_jsonl(const fs::path& path, const std::vector<ScanRecord>& scans) {
    std::string text;
    for (const ScanRecord& r : scans) {
        check_record(r);
        // nlohmann::ordered_json keeps DESIGN.md's field order in the file.
        nlohmann::ordered_json line;
        line["frame"] = r.frame;
        line["stamp"] = r.scan.stamp;
        line["angle_min"] = r.scan.angle_min;
        line["angle_increment"] = r.scan.angle_increment;
        line["range_min"] = r.scan.range_min;
        line["range_max"] = r.scan.range_max;
        json ranges = json::array(), sigmas = json::array(), boundary = json::array();
        for (std::size_t i = 0; i < r.scan.ranges.size(); ++i)
            ranges.push_back(beam_value(r.scan.ranges[i], "ranges", i));
        for (std::size_t i = 0; i < r.scan.sigmas.size(); ++i)
            sigmas.push_back(beam_value(r.scan.sigmas[i], "sigmas", i));
        const auto rows = [](const std::vector<float>& values) {
            json out = json::array();
            for (float b : values)
                out.push_back(std::isfinite(b) ? json(shortest(b)) : json(nullptr));
            return out;
        };
        boundary = rows(r.boundary);
        line["ranges"] = ranges;
        line["sigmas"] = sigmas;
        line["columns"] = r.columns;
        line["boundary"] = boundary;
        if (!r.raw_boundary.empty()) line["raw_boundary"] = rows(r.raw_boundary);
        // Rounded to 4 decimals: a scan's confidence is not known better.
        if (r.confidence) line["confidence"] = std::round(*r.confidence * 1e4) / 1e4;
        text += line.dump();
        text += '\n';
    }
    write_file_atomic(path, text);
}

std::vector<ScanRecord> read_scans_jsonl(const fs::path& path) {
    LineReader reader(path);
    std::vector<ScanRecord> scans;
    std::string line;
    while (reader.next(line)) {
        if (trim(line).empty()) continue;
        const Where at{reader.file(), reader.line_number()};
        json object;
        try {
            object = json::parse(line);
        } catch (const json::parse_error& e) {
            bad(at, std::string("invalid JSON (truncated line?): ") + e.what());
        } catch (const json::exception& e) {
            // e.g. out_of_range for a number beyond a double (found by fuzzing)
            bad(at, std::string("invalid JSON: ") + e.what());
        }
        try {
            scans.push_back(parse_record(object, at));
            scans.back().line = reader.line_number();
        } catch (const json::exception& e) {
            bad(at, std::string("unexpected JSON value: ") + e.what());
        }
    }
    return scans;
}

}  // namespace monoscan::io
