#include "io/walls_jsonl.hpp"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace monoscan::io {
using nlohmann::json;

void write_walls_jsonl(const std::filesystem::path& path, const std::vector<WallRecord>& walls) {
    std::string text;
    for (const WallRecord& w : walls) {
        json segments = json::array();
        for (const auto& s : w.segments)
            segments.push_back({s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.points});
        text += json{{"frame", w.frame},
                     {"status", w.status},
                     {"unknown_beams", w.unknown_beams},
                     {"segments", segments}}
                    .dump() +
                "\n";
    }
    write_file_atomic(path, text);
}

std::vector<WallRecord> read_walls_jsonl(const std::filesystem::path& path) {
    LineReader reader(path);
    std::vector<WallRecord> out;
    std::string line;
    while (reader.next(line)) {
        if (trim(line).empty()) continue;
        const auto fail = [&](const std::string& why) {
            throw Error(reader.file(), reader.line_number(), why);
        };
        try {
            const json j = json::parse(line);
            WallRecord w;
            w.frame = j.at("frame").get<int>();
            w.status = j.at("status").get<std::string>();
            w.unknown_beams = j.at("unknown_beams").get<int>();
            for (const json& s : j.at("segments")) {
                if (!s.is_array() || s.size() != 5)
                    fail("a segment is not [ax, ay, bx, by, points]");
                segment::WallSegment seg;
                seg.a = {s[0].get<double>(), s[1].get<double>()};
                seg.b = {s[2].get<double>(), s[3].get<double>()};
                seg.points = s[4].get<int>();
                if (!seg.a.allFinite() || !seg.b.allFinite()) fail("a segment is not finite");
                w.segments.push_back(seg);
            }
            out.push_back(std::move(w));
        } catch (const json::exception& e) {
            fail(std::string("invalid walls record: ") + e.what());
        }
    }
    return out;
}

}  // namespace monoscan::io
