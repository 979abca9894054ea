#pragma once
// A terminal progress bar for long commands: count, rate, ETA. It draws on stderr only when
// both stdout and stderr are terminals and it is not quiet, so logs and pipes stay clean.

#include <chrono>
#include <cstddef>
#include <string>

namespace monoscan::io {

class Progress {
  public:
    Progress(std::string label, std::size_t total, bool quiet);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void tick(std::size_t n = 1);
    void finish();  ///< draws the final state and ends the line (also done by the destructor)
    bool enabled() const { return enabled_; }
    /// The line that would be drawn after `done` of `total` items in `seconds` (for tests).
    static std::string render(const std::string& label, std::size_t done, std::size_t total,
                              double seconds, int width = 30);

  private:
    void draw(bool force);
    std::string label_;
    std::size_t total_ = 0, done_ = 0;
    bool enabled_ = false, finished_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace monoscan::io
