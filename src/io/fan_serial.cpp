#include "io/fan_serial.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include "core/error.hpp"

namespace monoscan::io {

namespace fs = std::filesystem;

namespace {

void make_raw(int fd) {
    termios t{};
    if (tcgetattr(fd, &t) != 0) return;
    cfmakeraw(&t);
    cfsetispeed(&t, B9600);
    cfsetospeed(&t, B9600);
    tcsetattr(fd, TCSANOW, &t);
}

}  // namespace

SerialFan::SerialFan(const fs::path& device, const fs::path& reply, int timeout_ms)
    : device_name_(device.string()), timeout_ms_(timeout_ms) {
    if (timeout_ms < 0 || timeout_ms > 60000)
        throw std::invalid_argument("SerialFan: timeout_ms must be in 0..60000");
    struct stat st {};
    const bool plain = ::stat(device_name_.c_str(), &st) != 0 || S_ISREG(st.st_mode);
    write_fd_ = plain
                    ? ::open(device_name_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)
                    : ::open(device_name_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (write_fd_ < 0) throw Error(device_name_, 0, "cannot open the fan's serial device");
    if (!plain && ::isatty(write_fd_) != 0) make_raw(write_fd_);
    if (!reply.empty()) {
        read_fd_ = ::open(reply.string().c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (read_fd_ < 0) {
            ::close(write_fd_);
            throw Error(reply.string(), 0, "cannot open the fan's reply file");
        }
        read_tty_ = ::isatty(read_fd_) != 0;
    } else if (!plain) {
        read_fd_ = write_fd_;
        read_tty_ = true;
    }
}

SerialFan::~SerialFan() {
    if (read_fd_ >= 0 && read_fd_ != write_fd_) ::close(read_fd_);
    if (write_fd_ >= 0) ::close(write_fd_);
}

std::string SerialFan::command(int duty_percent) {
    return "FAN " + std::to_string(duty_percent) + "\n";
}

bool SerialFan::set_speed(int duty_percent) {
    if (duty_percent < 0 || duty_percent > 100)
        throw std::invalid_argument("fan speed must be a duty cycle of 0..100 %");
    const std::string line = command(duty_percent);
    std::size_t written = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms_);
    while (written < line.size()) {
        const ssize_t n = ::write(write_fd_, line.data() + written, line.size() - written);
        if (n > 0) {
            written += static_cast<std::size_t>(n);
        } else if (std::chrono::steady_clock::now() > deadline) {
            return false;  // the line is blocked: nobody is listening
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    if (read_fd_ < 0) return false;
    const std::string expected = "OK " + std::to_string(duty_percent);
    while (true) {
        char buffer[256];
        const ssize_t n = ::read(read_fd_, buffer, sizeof buffer);
        if (n > 0) pending_.append(buffer, static_cast<std::size_t>(n));
        for (std::size_t eol; (eol = pending_.find('\n')) != std::string::npos;) {
            std::string answer = pending_.substr(0, eol);
            pending_.erase(0, eol + 1);
            if (!answer.empty() && answer.back() == '\r') answer.pop_back();
            if (answer == expected) return true;
        }
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) return false;
        if (n > 0) continue;
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
        if (read_tty_) {
            pollfd p{read_fd_, POLLIN, 0};
            ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 50)));
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min<long long>(left, 10)));
        }
    }
}

}  // namespace monoscan::io
