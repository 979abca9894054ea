#pragma once
// The bad-input catalogue's table (bad_input_catalogue_test.cpp): the shared valid inputs and
// the cases. A case's `setup` writes its bad input into the case's own folder; `args` and
// `message` may name {dir} (that folder), {data} (a 3-frame simulated dataset), {model},
// {scans} (a scan folder of {data}), {map}, {log} (a CARMEN log) and {camera} of the fixture.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace monoscan::catalogue {

namespace fs = std::filesystem;

struct Fixture {
    fs::path root;
};

struct Case {
    std::string name;     ///< gtest name: letters, digits and underscores
    std::string args;     ///< monoscan's arguments (shell words)
    int code = 1;         ///< 1 bad input, 2 wrong usage
    std::string message;  ///< text the one stderr line contains
    std::function<void(const fs::path& dir, const Fixture& f)> setup;
};

/// Makes the shared valid inputs in `root` (runs sim, train, scan).
void make_fixture(const fs::path& root);
/// Writes into `dir` every valid base file the cases mutate (the control test reads them).
void write_valid_inputs(const fs::path& dir, const Fixture& f);
/// Commands that must succeed on the valid inputs.
std::vector<std::string> valid_commands();

// Text of the valid base files, for the cases to edit.
std::string room_log(const std::string& pose3 = "1.4 1.0 0.0 1.4 1.0 0.0",
                     const std::string& beams3 = "5 2.0 2.1 2.2 2.1 2.0",
                     const std::string& max_range = "8");
std::string world_yaml(const std::string& extra_wall = "", const std::string& extra = "");
std::string camera_opencv(const std::string& fx = "200.", const std::string& extra = "");
std::string camera_ros(const std::string& data = "200, 0, 80, 0, 200, 60, 0, 0, 1",
                       const std::string& extra = "");
std::string map_yaml(const std::string& resolution = "0.1",
                     const std::string& origin = "[0.0, 0.0, 0.0]", const std::string& extra = "");

/// `text` with the first `from` replaced by `to`.
std::string replace_first(std::string text, const std::string& from, const std::string& to);
/// Writes `text` to `path`.
void write_text(const fs::path& path, const std::string& text);
/// Copies the fixture's dataset into dir / "ds" with `file`'s text `from` replaced by `to`.
void edited_dataset(const fs::path& dir, const Fixture& f, const std::string& file,
                    const std::string& from, const std::string& to);
/// A copy of fixture file `name` into dir / `out` with `from` replaced by `to`.
void edited_copy(const fs::path& dir, const Fixture& f, const std::string& name,
                 const std::string& out, const std::string& from, const std::string& to);

std::vector<Case> file_cases();   // catalogue_files.cpp
std::vector<Case> file_cases2();  // catalogue_files2.cpp
std::vector<Case> flag_cases();   // catalogue_flags.cpp
inline std::vector<Case> all_cases() {
    std::vector<Case> out = file_cases();
    for (auto* more : {&file_cases2, &flag_cases})
        for (Case& c : more()) out.push_back(std::move(c));
    return out;
}

}  // namespace monoscan::catalogue
