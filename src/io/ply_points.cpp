#include "io/ply_points.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace monoscan::io {

std::vector<Eigen::Vector3f> read_ply_points(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(file, 0, "cannot open the point cloud");
    std::string line;
    int line_no = 0;
    auto next = [&] {
        if (!std::getline(in, line))
            throw Error(file, line_no, "PLY header ends before end_header");
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
    };
    next();
    if (line != "ply") throw Error(file, 1, "not a PLY file (first line is not 'ply')");
    bool binary = false, have_format = false;
    long count = -1;
    std::vector<std::string> props;
    bool in_vertex = false;
    for (;;) {
        next();
        std::istringstream ls(line);
        std::string word;
        ls >> word;
        if (word == "end_header") break;
        if (word == "comment" || word == "obj_info" || word.empty()) continue;
        if (word == "format") {
            std::string fmt;
            ls >> fmt;
            if (fmt == "binary_little_endian")
                binary = true;
            else if (fmt != "ascii")
                throw Error(
                    file, line_no,
                    "PLY format '" + fmt + "' is not supported (binary_little_endian or ascii)");
            have_format = true;
        } else if (word == "element") {
            std::string name;
            long n = -1;
            ls >> name >> n;
            in_vertex = name == "vertex";
            if (in_vertex) {
                if (n < 0) throw Error(file, line_no, "bad vertex count");
                count = n;
            } else if (n != 0) {
                throw Error(file, line_no,
                            "element '" + name + "' is not supported (vertices only)");
            }
        } else if (word == "property") {
            std::string type, name;
            ls >> type >> name;
            if (in_vertex) {
                if (type != "float" && type != "float32")
                    throw Error(file, line_no,
                                "vertex property '" + name + "' is " + type + ", not float");
                props.push_back(name);
            }
        } else {
            throw Error(file, line_no, "unexpected PLY header line: " + line);
        }
    }
    if (!have_format) throw Error(file, line_no, "PLY header has no format line");
    if (count < 0) throw Error(file, line_no, "PLY header has no vertex element");
    if (props != std::vector<std::string>{"x", "y", "z"})
        throw Error(file, line_no, "vertex properties must be exactly float x, y, z");
    std::vector<Eigen::Vector3f> points(static_cast<std::size_t>(count));
    if (binary) {
        const std::string rest((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        if (rest.size() < static_cast<std::size_t>(count) * 12)
            throw Error(file, 0,
                        "truncated: " + std::to_string(count) + " vertices announced, " +
                            std::to_string(rest.size() / 12) + " present");
        for (std::size_t i = 0; i < points.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                std::uint32_t bits = 0;
                for (int b = 0; b < 4; ++b)
                    bits |= static_cast<std::uint32_t>(static_cast<unsigned char>(
                                rest[i * 12 + static_cast<std::size_t>(k) * 4 +
                                     static_cast<std::size_t>(b)]))
                            << (8 * b);
                points[i][k] = std::bit_cast<float>(bits);
            }
    } else {
        std::string token;
        for (std::size_t i = 0; i < points.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                if (!(in >> token))
                    throw Error(file, 0, "truncated: vertex " + std::to_string(i) + " is missing");
                char* end = nullptr;
                points[i][k] = std::strtof(token.c_str(), &end);
                if (end == token.c_str() || *end != '\0')
                    throw Error(file, 0,
                                "vertex " + std::to_string(i) + ": not a number: " + token);
            }
    }
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!points[i].allFinite())
            throw Error(file, 0, "vertex " + std::to_string(i) + " is not finite");
    return points;
}

void write_ply_points(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& points,
                      const std::string& comment) {
    std::string out = "ply\nformat binary_little_endian 1.0\n";
    if (!comment.empty()) out += "comment " + comment + "\n";
    out += "element vertex " + std::to_string(points.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& p : points)
        for (int k = 0; k < 3; ++k) {
            const auto bits = std::bit_cast<std::uint32_t>(p[k]);
            for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((bits >> (8 * b)) & 0xff));
        }
    write_file_atomic(path, out);
}

}  // namespace monoscan::io
