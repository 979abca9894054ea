#pragma once
// Errors for bad input: every message names the file (and line, where there is one) so the CLI
// can print it as one line. Misuse of an API throws std::invalid_argument instead.

#include <stdexcept>
#include <string>

namespace monoscan {

/// Bad input data: a file that is missing, truncated or malformed. `what()` reads
/// "<file>:<line>: <message>" (or "<file>: <message>" when line is 0).
class Error : public std::runtime_error {
  public:
    Error(std::string file, int line, const std::string& message);
    explicit Error(const std::string& message);  // input that is not a file (e.g. an argument)

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    int line_ = 0;
    std::string message_;
};

}  // namespace monoscan
