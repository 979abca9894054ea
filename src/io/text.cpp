#include "io/text.hpp"

#include <zlib.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include "core/error.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

void require_file(const fs::path& path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status)) throw Error(path.string(), 0, "file not found");
    if (fs::is_directory(status)) throw Error(path.string(), 0, "is a folder, expected a file");
}

LineReader::LineReader(const fs::path& path) : file_(path.string()), buffer_(1 << 12) {
    require_file(path);
    gzFile gz = gzopen(file_.c_str(), "rb");
    if (gz == nullptr) throw Error(file_, 0, "cannot open file");
    // 32 kB (zlib allocates three times this): opening one of a dataset's many small files stays
    // cheap.
    gzbuffer(gz, 1 << 15);
    gz_ = gz;
}

LineReader::~LineReader() {
    if (gz_ != nullptr) gzclose(static_cast<gzFile>(gz_));
}

bool LineReader::next(std::string& line) {
    auto* gz = static_cast<gzFile>(gz_);
    line.clear();
    bool got_any = false;
    for (;;) {
        char* got = gzgets(gz, buffer_.data(), static_cast<int>(buffer_.size()));
        if (got == nullptr) {
            int errnum = Z_OK;
            std::string message = gzerror(gz, &errnum);
            if (errnum != Z_OK && errnum != Z_STREAM_END) {
                // zlib prefixes the message with the path, which Error adds already.
                if (message.rfind(file_ + ": ", 0) == 0) message.erase(0, file_.size() + 2);
                throw Error(file_, line_number_ + 1,
                            "cannot read (truncated or corrupt gzip?): " + message);
            }
            break;  // end of file
        }
        got_any = true;
        const std::size_t n = std::strlen(got);
        line.append(got, n);
        if (n > 0 && got[n - 1] == '\n') break;
    }
    if (!got_any) return false;
    ++line_number_;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
}

std::string_view trim(std::string_view text) {
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!text.empty() && space(text.front())) text.remove_prefix(1);
    while (!text.empty() && space(text.back())) text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = text.find(separator, start);
        if (end == std::string_view::npos) {
            fields.push_back(text.substr(start));
            return fields;
        }
        fields.push_back(text.substr(start, end - start));
        start = end + 1;
    }
}

std::vector<std::string_view> split_whitespace(std::string_view text) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
        if (i > start) fields.push_back(text.substr(start, i - start));
    }
    return fields;
}

bool parse_double(std::string_view token, double& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars rejects '+'
    if (token.empty()) return false;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (ec == std::errc::result_out_of_range) {
        // Subnormal underflow is still a number; overflow is not representable.
        return false;
    }
    return ec == std::errc() && ptr == end;
}

double parse_finite(std::string_view token, const std::string& file, int line,
                    std::string_view what) {
    double value = 0.0;
    if (token.empty()) throw Error(file, line, std::string(what) + ": missing number");
    if (!parse_double(token, value)) {
        // YAML's spellings of the non-finite values (yaml-cpp reads them as numbers).
        std::string lower(token);
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower == ".nan") throw Error(file, line, std::string(what) + ": NaN is not allowed");
        if (lower == ".inf" || lower == "+.inf" || lower == "-.inf")
            throw Error(file, line, std::string(what) + ": infinite value is not allowed");
        throw Error(file, line,
                    std::string(what) + ": expected a number, got '" + std::string(token) + "'");
    }
    if (std::isnan(value)) throw Error(file, line, std::string(what) + ": NaN is not allowed");
    if (!std::isfinite(value))
        throw Error(file, line, std::string(what) + ": infinite value is not allowed");
    return value;
}

double parse_coordinate(std::string_view token, const std::string& file, int line,
                        std::string_view what) {
    const double value = parse_finite(token, file, line, what);
    if (std::abs(value) > kMaxCoordinateM)
        throw Error(file, line,
                    std::string(what) + ": " + std::string(token) +
                        " m is beyond the position limit of +-" + format_number(kMaxCoordinateM) +
                        " m");
    return value;
}

long long parse_integer(std::string_view token, const std::string& file, int line,
                        std::string_view what) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    long long value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (token.empty() || ec != std::errc() || ptr != end)
        throw Error(file, line,
                    std::string(what) + ": expected an integer, got '" + std::string(token) + "'");
    return value;
}

namespace {
template <typename T>
std::string format_any(T value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[64];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    (void)ec;  // 64 characters always suffice for the shortest form
    return std::string(buffer, ptr);
}
}  // namespace

std::string format_number(double value) { return format_any(value); }
std::string format_number(float value) { return format_any(value); }

}  // namespace monoscan::io
