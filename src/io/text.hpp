#pragma once
// Shared helpers for io's text formats: a line reader over plain or gzip files, strict number
// parsing that names the file and line on failure, and shortest round-trip number formatting.
// Every reader in io uses these, so all formats reject bad input the same way.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace monoscan::io {

/// The position limit of every pose read from a file (CARMEN logs, frame tables, trajectories,
/// command-line poses), metres from the origin. 1000 km holds any map a robot builds and keeps
/// squares and sums of coordinates far from overflow; a pose past it is a broken file.
inline constexpr double kMaxCoordinateM = 1e6;

/// Throws monoscan::Error(path, 0, ...) unless `path` names an existing regular file.
void require_file(const std::filesystem::path& path);

/// Reads a text file line by line, transparently decompressing gzip (zlib's gzopen reads plain
/// files as they are). Lines are returned without the trailing "\n" or "\r\n".
class LineReader {
  public:
    /// Throws monoscan::Error when the file is missing or cannot be opened.
    explicit LineReader(const std::filesystem::path& path);
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    /// The next line into `line`; false at the end of the file. Throws monoscan::Error on a
    /// read error or a truncated gzip stream.
    bool next(std::string& line);
    int line_number() const { return line_number_; }  ///< 1-based number of the last line read
    const std::string& file() const { return file_; }

  private:
    void* gz_ = nullptr;  // gzFile, kept opaque so that zlib stays a private dependency
    std::string file_;
    int line_number_ = 0;
    std::vector<char> buffer_;
};

/// `text` without leading and trailing spaces, tabs and carriage returns.
std::string_view trim(std::string_view text);
/// Splits on `separator`, keeping empty fields ("a,,b" -> {"a", "", "b"}).
std::vector<std::string_view> split(std::string_view text, char separator);
/// Splits on runs of spaces and tabs, dropping empty fields.
std::vector<std::string_view> split_whitespace(std::string_view text);

/// Strict parse of a whole token as a double: accepts "inf"/"nan" spellings as IEEE values
/// (callers decide whether those are allowed); false on anything else.
bool parse_double(std::string_view token, double& value);

/// A finite number, or monoscan::Error "<file>:<line>: <what>: ..." naming what is wrong.
double parse_finite(std::string_view token, const std::string& file, int line,
                    std::string_view what);
/// A position coordinate: finite and within +-kMaxCoordinateM, or monoscan::Error naming the
/// limit.
double parse_coordinate(std::string_view token, const std::string& file, int line,
                        std::string_view what);
/// An integer (no fraction, no exponent), or monoscan::Error.
long long parse_integer(std::string_view token, const std::string& file, int line,
                        std::string_view what);

/// Shortest text that reads back to exactly the same value ("inf", "-inf", "nan" for
/// non-finite values).
std::string format_number(double value);
std::string format_number(float value);

}  // namespace monoscan::io
