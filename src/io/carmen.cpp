#include "io/carmen.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {
// The range limit of a laser: 10 km, two orders above any laser a robot carries (SICK LMS: 80 m),
// so that range_max never stretches a map (each no-return beam is free space up to it).
constexpr double kMaxLaserRangeM = 1e4;

constexpr double kDefaultFovDeg = 180.0;

// The comment word before a laser line's confidence (pipeline/scan_confidence.hpp).
constexpr const char* kConfidenceTag = "monoscan_confidence";

// PARAM names for an old-style laser (FLASER = front, RLASER = rear).
struct LaserParams {
    const char* fov[2];
    const char* resolution[2];
    const char* max_range;
};
constexpr LaserParams kFront{{"laser_front_laser_fov", "robot_front_laser_fov"},
                             {"laser_front_laser_resolution", "robot_front_laser_resolution"},
                             "robot_front_laser_max"};
constexpr LaserParams kRear{{"laser_rear_laser_fov", "robot_rear_laser_fov"},
                            {"laser_rear_laser_resolution", "robot_rear_laser_resolution"},
                            "robot_rear_laser_max"};

bool is_geometry_param(const std::string& name) {
    for (const LaserParams* p : {&kFront, &kRear}) {
        for (int i = 0; i < 2; ++i)
            if (name == p->fov[i] || name == p->resolution[i]) return true;
        if (name == p->max_range) return true;
    }
    return false;
}

// Beams spaced `res` apart fill a field of view `fov` (radians) when their span is within one
// beam of it: 181 beams at 1 degree over 180 (CARMEN's odd count) and 180 beams (the last beam
// left out) both fit. The reader and the writer share this rule.
bool beams_fit_fov(std::size_t n, double fov, double res) {
    const double span = static_cast<double>(n > 0 ? n - 1 : 0) * res;
    return std::abs(span - fov) <= res * 1.001 + 1e-12;
}

struct OldGeometry {
    double angle_min = 0.0, increment = 0.0, range_max = 0.0;
};

double param_number(const std::map<std::string, std::string>& params, const char* name) {
    const auto it = params.find(name);
    if (it == params.end()) return NAN;
    double v = NAN;
    parse_double(it->second, v);  // validated when the PARAM line was read
    return v;
}

double first_param(const std::map<std::string, std::string>& params, const char* const names[2]) {
    for (int i = 0; i < 2; ++i) {
        const double v = param_number(params, names[i]);
        if (!std::isnan(v)) return v;
    }
    return NAN;
}

// CARMEN's rules for old-style lines (see carmen.hpp).
OldGeometry old_geometry(const std::map<std::string, std::string>& params, const LaserParams& p,
                         std::size_t n, const CarmenReadOptions& options, const std::string& file,
                         int line) {
    double fov = first_param(params, p.fov);
    const bool have_fov = !std::isnan(fov);
    if (!have_fov) fov = kDefaultFovDeg;
    // Some logs (csail) give the field of view in radians; no laser has a 6-degree fov.
    fov = fov <= 2.0 * std::numbers::pi + 1e-6 ? fov : fov * kDeg;
    double res = first_param(params, p.resolution);
    const bool have_res = !std::isnan(res);
    if (have_res) {
        res *= kDeg;
    } else {
        // carmen_laser_guess_angle_increment: an even count leaves out the last beam.
        res = n <= 1 ? fov : fov / static_cast<double>(n % 2 == 0 ? n : n - 1);
    }
    if (have_fov && have_res && !beams_fit_fov(n, fov, res))
        throw Error(file, line,
                    "wrong beam count: " + std::to_string(n) +
                        " readings do not fit the PARAM "
                        "field of view " +
                        format_number(fov / kDeg) + " deg at resolution " +
                        format_number(res / kDeg) + " deg");
    OldGeometry g;
    g.angle_min = -0.5 * fov;
    g.increment = res;
    const double param_max = param_number(params, p.max_range);
    g.range_max = options.max_range_override_m > 0 ? options.max_range_override_m
                  : !std::isnan(param_max)         ? param_max
                                                   : options.default_max_range_m;
    if (!(g.range_max > 0.0 && g.range_max <= kMaxLaserRangeM))
        throw Error(file, line,
                    "maximum range " + format_number(g.range_max) + " m (PARAM " + p.max_range +
                        ") is not in (0, " + format_number(kMaxLaserRangeM) + "] m");
    return g;
}

class Tokens {
  public:
    Tokens(const std::vector<std::string_view>& tokens, const std::string& file, int line,
           const char* message)
        : t_(tokens), file_(file), line_(line), message_(message) {}
    std::size_t size() const { return t_.size(); }
    std::string_view text(std::size_t i) const { return t_[i]; }
    // The fast path parses without building the error text; only failures pay for it.
    double number(std::size_t i, const char* what) const {
        double v = 0.0;
        if (parse_double(t_[i], v) && std::isfinite(v)) return v;
        return parse_finite(t_[i], file_, line_, std::string(message_) + " " + what);
    }
    // A position: finite and within kMaxCoordinateM of the origin (text.hpp).
    double coordinate(std::size_t i, const char* what) const {
        const double v = number(i, what);
        if (std::abs(v) <= kMaxCoordinateM) return v;
        throw Error(file_, line_,
                    std::string(message_) + " " + what + ": " + std::string(t_[i]) +
                        " m is beyond the position limit of +-" + format_number(kMaxCoordinateM) +
                        " m");
    }
    double reading(std::size_t i, std::size_t beam) const {
        double v = 0.0;
        if (parse_double(t_[i], v) && std::isfinite(v) && v >= 0) return v;
        const std::string what = std::string(message_) + " reading " + std::to_string(beam);
        v = parse_finite(t_[i], file_, line_, what);
        throw Error(file_, line_, what + ": negative range");
    }
    std::size_t count(std::size_t i, const char* what) const {
        const long long n = parse_integer(t_[i], file_, line_, std::string(message_) + " " + what);
        if (n < 0 || n > 1000000)
            throw Error(
                file_, line_,
                std::string(message_) + " " + what + ": impossible count " + std::to_string(n));
        return static_cast<std::size_t>(n);
    }
    [[noreturn]] void fail(const std::string& why) const {
        throw Error(file_, line_, std::string(message_) + ": " + why);
    }
    void require(std::size_t expected, const char* what) const {
        if (t_.size() == expected) return;
        throw Error(file_, line_,
                    std::string(message_) + ": expected " + std::to_string(expected) +
                        " fields, found " + std::to_string(t_.size()) + " (" + what + ")");
    }

  private:
    const std::vector<std::string_view>& t_;
    const std::string& file_;
    int line_;
    const char* message_;
};

// Readings >= the maximum range are "nothing within range", 0 is "no valid reading".
float to_range(double reading, double range_max) {
    if (reading >= range_max) return INFINITY;
    if (reading == 0.0) return NAN;
    return static_cast<float>(reading);
}

CarmenLaser parse_old_laser(const Tokens& t, CarmenLaser::Kind kind, const OldGeometry& g) {
    const std::size_t n = t.count(1, "beam count");
    t.require(n + 11, "truncated line or wrong beam count");
    CarmenLaser laser;
    laser.kind = kind;
    RangeScan& s = laser.scan;
    s.angle_min = g.angle_min;
    s.angle_increment = g.increment;
    s.range_min = 0.0;
    s.range_max = g.range_max;
    s.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.ranges[i] = to_range(t.reading(2 + i, i), g.range_max);
    std::size_t k = 2 + n;
    laser.laser_pose =
        Pose2(t.coordinate(k, "x"), t.coordinate(k + 1, "y"), t.number(k + 2, "theta"));
    laser.robot_pose = Pose2(t.coordinate(k + 3, "odom_x"), t.coordinate(k + 4, "odom_y"),
                             t.number(k + 5, "odom_theta"));
    s.stamp = t.number(k + 6, "timestamp");
    laser.host = std::string(t.text(k + 7));
    laser.logger_timestamp = t.number(k + 8, "logger_timestamp");
    return laser;
}

CarmenLaser parse_robot_laser(const Tokens& t) {
    if (t.size() < 10) t.require(10, "truncated line");
    CarmenLaser laser;
    laser.kind = CarmenLaser::Kind::kRobotLaser1;
    RangeScan& s = laser.scan;
    laser.laser_type = static_cast<int>(t.count(1, "laser_type"));
    s.angle_min = t.number(2, "start_angle");
    t.number(3, "fov");  // implied by start, resolution and count; checked, not stored
    s.angle_increment = t.number(4, "angular_resolution");
    s.range_max = t.number(5, "maximum_range");
    if (s.range_max <= 0) t.fail("maximum_range must be positive");
    if (s.range_max > kMaxLaserRangeM)
        t.fail("maximum_range " + format_number(s.range_max) + " m is beyond the range limit of " +
               format_number(kMaxLaserRangeM) + " m");
    if (s.angle_increment == 0) t.fail("angular_resolution must not be 0");
    laser.accuracy = t.number(6, "accuracy");
    laser.remission_mode = static_cast<int>(t.count(7, "remission_mode"));
    const std::size_t n = t.count(8, "num_readings");
    if (t.size() < 10 + n) t.require(n + 24, "truncated line or wrong beam count");
    const std::size_t m = t.count(9 + n, "num_remissions");
    t.require(n + m + 24, "truncated line or wrong beam or remission count");
    s.range_min = 0.0;
    s.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.ranges[i] = to_range(t.reading(9 + i, i), s.range_max);
    laser.remissions.resize(m);
    for (std::size_t i = 0; i < m; ++i)
        laser.remissions[i] = static_cast<float>(t.number(10 + n + i, "remission"));
    std::size_t k = 10 + n + m;
    laser.laser_pose = Pose2(t.coordinate(k, "laser_x"), t.coordinate(k + 1, "laser_y"),
                             t.number(k + 2, "laser_theta"));
    laser.robot_pose = Pose2(t.coordinate(k + 3, "robot_x"), t.coordinate(k + 4, "robot_y"),
                             t.number(k + 5, "robot_theta"));
    laser.tv = t.number(k + 6, "tv");
    laser.rv = t.number(k + 7, "rv");
    laser.forward_safety_dist = t.number(k + 8, "forward_safety_dist");
    laser.side_safety_dist = t.number(k + 9, "side_safety_dist");
    laser.turn_axis = t.number(k + 10, "turn_axis");
    s.stamp = t.number(k + 11, "timestamp");
    laser.host = std::string(t.text(k + 12));
    laser.logger_timestamp = t.number(k + 13, "logger_timestamp");
    return laser;
}

CarmenOdom parse_odom(const Tokens& t) {
    t.require(10, "truncated line");
    CarmenOdom o;
    o.pose = Pose2(t.coordinate(1, "x"), t.coordinate(2, "y"), t.number(3, "theta"));
    o.tv = t.number(4, "tv");
    o.rv = t.number(5, "rv");
    o.accel = t.number(6, "accel");
    o.timestamp = t.number(7, "timestamp");
    o.host = std::string(t.text(8));
    o.logger_timestamp = t.number(9, "logger_timestamp");
    return o;
}

}  // namespace

CarmenLog read_carmen(const fs::path& path, const CarmenReadOptions& options) {
    if (!(options.default_max_range_m > 0) || options.max_range_override_m < 0)
        throw std::invalid_argument("CarmenReadOptions: max ranges must be positive");
    LineReader reader(path);
    const std::string& file = reader.file();
    CarmenLog log;
    std::string line;
    // Geometry of old-style lasers depends on the PARAMs so far and the beam count; cache it.
    std::optional<OldGeometry> cached[2];
    std::size_t cached_n[2] = {0, 0};
    std::optional<double> confidence;  // of the next laser line
    while (reader.next(line)) {
        const int n = reader.line_number();
        const std::vector<std::string_view> fields = split_whitespace(line);
        if (fields.empty()) continue;
        if (fields[0].front() == '#') {
            // `# monoscan_confidence C`: the confidence of the laser line that follows.
            if (fields.size() >= 2 && fields[0] == "#" && fields[1] == kConfidenceTag) {
                if (fields.size() < 3) throw Error(file, n, "confidence comment: no value");
                const double c = parse_finite(fields[2], file, n, "confidence");
                if (c < 0.0 || c > 1.0) throw Error(file, n, "confidence: must be in [0, 1]");
                confidence = c;
            }
            continue;
        }
        const std::string_view type = fields[0];
        if (type == "PARAM") {
            if (fields.size() < 3)
                throw Error(file, n, "PARAM: expected a name and a value (truncated line)");
            const std::string name(fields[1]);
            if (is_geometry_param(name)) {
                const double v = parse_finite(fields[2], file, n, "PARAM " + name);
                if (v <= 0) throw Error(file, n, "PARAM " + name + ": must be positive");
                cached[0].reset();
                cached[1].reset();
            }
            log.params[name] = std::string(fields[2]);
        } else if (type == "FLASER" || type == "RLASER") {
            const bool front = type == "FLASER";
            const Tokens t(fields, file, n, front ? "FLASER" : "RLASER");
            if (fields.size() < 2) t.require(2, "truncated line");
            const std::size_t beams = t.count(1, "beam count");
            const int k = front ? 0 : 1;
            if (!cached[k] || cached_n[k] != beams) {
                cached[k] =
                    old_geometry(log.params, front ? kFront : kRear, beams, options, file, n);
                cached_n[k] = beams;
            }
            log.lasers.push_back(parse_old_laser(
                t, front ? CarmenLaser::Kind::kFront : CarmenLaser::Kind::kRear, *cached[k]));
            log.lasers.back().line = n;
            log.lasers.back().confidence = std::exchange(confidence, std::nullopt);
        } else if (type == "ROBOTLASER1") {
            const Tokens t(fields, file, n, "ROBOTLASER1");
            CarmenLaser laser = parse_robot_laser(t);
            laser.line = n;
            laser.confidence = std::exchange(confidence, std::nullopt);
            log.lasers.push_back(std::move(laser));
        } else if (type == "ODOM") {
            log.odometry.push_back(parse_odom(Tokens(fields, file, n, "ODOM")));
        } else {
            ++log.skipped_lines;
        }
    }
    return log;
}

namespace {

std::string word(const std::string& host) {
    if (host.empty()) return "nohost";
    if (host.find_first_of(" \t\r\n") != std::string::npos)
        throw std::invalid_argument("write_carmen: host '" + host + "' contains white space");
    return host;
}

void append(std::string& out, double v) {
    if (!std::isfinite(v)) throw std::invalid_argument("write_carmen: non-finite value");
    out += ' ';
    out += format_number(v);
}

void append_pose(std::string& out, const Pose2& p) {
    append(out, p.x);
    append(out, p.y);
    append(out, p.theta);
}

// A reading for a range, in millimetres (`%.3f`, as CARMEN's own logger writes them): a
// 1081-beam line stays under 8,000 characters, which GMapping's line buffers hold.
//  - +inf -> no_return_reading(range_max): strictly above both the maximum range (so this
//    reader gives +inf back) and GMapping's default limit of 80 m (so GMapping drops the beam
//    instead of drawing a wall at range_max);
//  - NaN -> 0 (no valid reading);
//  - a finite range is rounded to the millimetre, but never onto range_max or 0, which would
//    read back as +inf or NaN: such a value is moved one millimetre inwards.
void append_reading(std::string& out, float range, double range_max) {
    out += ' ';
    if (std::isnan(range)) {
        out += '0';
        return;
    }
    if (range < 0) throw std::invalid_argument("write_carmen: negative range");
    double mm = range == INFINITY ? std::ceil(no_return_reading(range_max) * 1000.0)
                                  : std::round(static_cast<double>(range) * 1000.0);
    if (range != INFINITY) {
        if (static_cast<double>(range) < range_max && mm / 1000.0 >= range_max)
            mm = std::ceil(range_max * 1000.0) - 1.0;
        mm = std::max(mm, 1.0);
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", mm / 1000.0);
    out += text;
}

void append_tail(std::string& out, double stamp, const std::string& host, double logger) {
    append(out, stamp);
    out += ' ';
    out += word(host);
    append(out, logger);
    out += '\n';
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

// The form old-style lines can state: increasing angles, first beam at -fov/2. A scan with a
// negative increment is reversed; one that is not centred on the laser's axis (a camera whose
// principal point is off-centre, or that looks sideways) gets invalid beams (written as 0) on
// its short side, so that its real beams keep their exact angles.
RangeScan centred(const RangeScan& scan, const char* message) {
    const auto fail = [&](const std::string& why) {
        throw std::invalid_argument(std::string("write_carmen: ") + message + " at stamp " +
                                    format_number(scan.stamp) + ": " + why +
                                    " (use Kind::kRobotLaser1, which states its geometry)");
    };
    if (!(scan.angle_increment != 0) || !std::isfinite(scan.angle_increment) ||
        !std::isfinite(scan.angle_min))
        fail("needs a finite, non-zero angle_increment");
    if (!(scan.range_max > 0) || !std::isfinite(scan.range_max))
        fail("needs a positive, finite range_max");
    if (scan.size() < 2) fail("needs at least two beams");
    RangeScan s = scan;
    if (s.angle_increment < 0) {
        s.angle_min = scan.angle_max();
        s.angle_increment = -scan.angle_increment;
        std::reverse(s.ranges.begin(), s.ranges.end());
        std::reverse(s.sigmas.begin(), s.sigmas.end());
    }
    const double d = s.angle_increment, left = -s.angle_min, right = s.angle_max();
    // Within one beam of centred (CARMEN's own 180 beams over 180 degrees) needs no padding.
    const auto pad = beams_fit_fov(s.size(), 2.0 * left, d)
                         ? 0LL
                         : static_cast<long long>(std::llround(std::abs(right - left) / d));
    if (pad > 100000) fail("is too far off-centre to pad");
    if (right > left) {
        s.ranges.insert(s.ranges.begin(), static_cast<std::size_t>(pad), NAN);
        s.angle_min -= static_cast<double>(pad) * d;
    } else {
        s.ranges.insert(s.ranges.end(), static_cast<std::size_t>(pad), NAN);
    }
    s.sigmas.clear();  // not written
    const double fov = -2.0 * s.angle_min;
    // Readers take a field of view of at most 2*pi as radians (see carmen.hpp).
    if (!(fov / kDeg > 2.0 * std::numbers::pi + 1e-6) || fov > 2.0 * std::numbers::pi + 1e-9)
        fail("field of view must be between 6.3 and 360 degrees");
    return s;
}

// The one geometry all FLASER (or RLASER) lines of a log share, as PARAM lines.
std::string old_laser_params(const std::vector<CarmenLaser>& lasers, CarmenLaser::Kind kind,
                             const LaserParams& p, const char* message) {
    const CarmenLaser* first = nullptr;
    for (const CarmenLaser& l : lasers) {
        if (l.kind != kind) continue;
        const RangeScan& s = l.scan;
        if (first == nullptr) {
            first = &l;
        } else if (!same(s.angle_min, first->scan.angle_min) ||
                   !same(s.angle_increment, first->scan.angle_increment) ||
                   !same(s.range_max, first->scan.range_max)) {
            throw std::invalid_argument(
                std::string("write_carmen: ") + message + " at stamp " + format_number(s.stamp) +
                ": geometry differs from the first scan; PARAM lines state one geometry per "
                "laser (use Kind::kRobotLaser1, which states its geometry)");
        }
    }
    if (first == nullptr) return "";
    const RangeScan& s = first->scan;
    const auto param = [](const char* name, double value) {
        return std::string("PARAM ") + name + " " + format_number(value) + " 0 nohost 0\n";
    };
    return param(p.fov[0], -2.0 * s.angle_min / kDeg) +
           param(p.resolution[0], s.angle_increment / kDeg) + param(p.max_range, s.range_max);
}

void append_laser(std::string& out, const CarmenLaser& l) {
    const RangeScan& s = l.scan;
    if (l.confidence) {
        if (!(*l.confidence >= 0.0 && *l.confidence <= 1.0))
            throw std::invalid_argument("write_carmen: confidence must be in [0, 1]");
        out += std::string("# ") + kConfidenceTag + " " +
               format_number(std::round(*l.confidence * 1e4) / 1e4) + "\n";
    }
    if (l.kind == CarmenLaser::Kind::kRobotLaser1) {
        out += "ROBOTLASER1 " + std::to_string(l.laser_type);
        append(out, s.angle_min);
        append(out, s.size() > 0 ? static_cast<double>(s.size() - 1) * s.angle_increment : 0.0);
        append(out, s.angle_increment);
        append(out, s.range_max);
        append(out, l.accuracy);
        out += ' ' + std::to_string(l.remission_mode) + ' ' + std::to_string(s.size());
        for (float r : s.ranges) append_reading(out, r, s.range_max);
        out += ' ' + std::to_string(l.remissions.size());
        for (float r : l.remissions) append(out, r);
        append_pose(out, l.laser_pose);
        append_pose(out, l.robot_pose);
        for (double v : {l.tv, l.rv, l.forward_safety_dist, l.side_safety_dist, l.turn_axis})
            append(out, v);
    } else {
        out += l.kind == CarmenLaser::Kind::kFront ? "FLASER " : "RLASER ";
        out += std::to_string(s.size());
        for (float r : s.ranges) append_reading(out, r, s.range_max);
        append_pose(out, l.laser_pose);
        append_pose(out, l.robot_pose);
    }
    append_tail(out, s.stamp, l.host, l.logger_timestamp);
}

void append_odom(std::string& out, const CarmenOdom& o) {
    out += "ODOM";
    append_pose(out, o.pose);
    append(out, o.tv);
    append(out, o.rv);
    append(out, o.accel);
    append_tail(out, o.timestamp, o.host, o.logger_timestamp);
}

std::string carmen_text(const CarmenLog& log) {
    std::string out =
        "# CARMEN log written by monoscan\n# message formats defined: PARAM ODOM "
        "FLASER RLASER ROBOTLASER1\n";
    for (const auto& [name, value] : log.params) {
        if (is_geometry_param(name)) continue;  // restated below from the scans themselves
        if (name.find_first_of(" \t\r\n") != std::string::npos || value.empty() ||
            value.find_first_of(" \t\r\n") != std::string::npos)
            throw std::invalid_argument("write_carmen: PARAM '" + name +
                                        "' has white space or an empty value");
        out += "PARAM " + name + " " + value + " 0 nohost 0\n";
    }
    std::vector<CarmenLaser> lasers = log.lasers;
    for (CarmenLaser& l : lasers) {
        if (l.kind == CarmenLaser::Kind::kFront) l.scan = centred(l.scan, "FLASER");
        if (l.kind == CarmenLaser::Kind::kRear) l.scan = centred(l.scan, "RLASER");
    }
    out += old_laser_params(lasers, CarmenLaser::Kind::kFront, kFront, "FLASER");
    out += old_laser_params(lasers, CarmenLaser::Kind::kRear, kRear, "RLASER");
    // Lasers and odometry merged by time; odometry first among equal stamps.
    std::size_t i = 0, j = 0;
    while (i < lasers.size() || j < log.odometry.size()) {
        if (j < log.odometry.size() &&
            (i == lasers.size() || log.odometry[j].timestamp <= lasers[i].scan.stamp)) {
            append_odom(out, log.odometry[j++]);
        } else {
            append_laser(out, lasers[i++]);
        }
    }
    return out;
}

}  // namespace

void write_carmen(const fs::path& path, const CarmenLog& log) {
    const std::string text = carmen_text(log);
    if (path.extension() != ".gz") {
        write_file_atomic(path, text);
        return;
    }
    write_atomic_with(path, [&](const fs::path& tmp) {
        gzFile gz = gzopen(tmp.string().c_str(), "wb");
        if (gz == nullptr) throw Error(path.string(), 0, "cannot write file");
        std::size_t done = 0;
        bool ok = true;
        while (ok && done < text.size()) {
            const auto chunk =
                static_cast<unsigned>(std::min<std::size_t>(text.size() - done, 1u << 20));
            ok = gzwrite(gz, text.data() + done, chunk) == static_cast<int>(chunk);
            done += chunk;
        }
        if (gzclose(gz) != Z_OK || !ok) throw Error(path.string(), 0, "cannot write gzip file");
    });
}

}  // namespace monoscan::io
