#pragma once
// The fan's microcontroller on a serial line (Zeltner 3.1.3, 3.2.6: an Arduino turns commands
// from its serial interface into the fans' 25 kHz PWM signal). The thesis does not give the
// byte format; ours is one ASCII line per command, "FAN <duty>\n" with the duty cycle in percent
// for both fans (0 = off), which the firmware acknowledges with "OK <duty>\n" (docs/cluster.md).

#include <filesystem>
#include <string>

#include "cluster/movement.hpp"

namespace monoscan::io {

class SerialFan final : public cluster::FanController {
  public:
    /// `device`: a serial port or pty (set to raw 9600 baud), or a plain file that collects the
    /// commands. Answers are read from `reply` (empty = from the device itself; a plain file
    /// without a reply file never answers). Throws monoscan::Error naming the path when it
    /// cannot be opened.
    explicit SerialFan(const std::filesystem::path& device, const std::filesystem::path& reply = {},
                       int timeout_ms = 1000);
    ~SerialFan() override;
    SerialFan(const SerialFan&) = delete;
    SerialFan& operator=(const SerialFan&) = delete;

    /// Writes the command and waits up to the timeout for its acknowledgement; false without
    /// one (a fan that does not answer). Throws std::invalid_argument for a duty outside 0..100.
    [[nodiscard]] bool set_speed(int duty_percent) override;

    /// The command line for a duty cycle, "FAN 100\n".
    [[nodiscard]] static std::string command(int duty_percent);

  private:
    std::string device_name_;
    int write_fd_ = -1;
    int read_fd_ = -1;  ///< -1: nothing to read answers from
    bool read_tty_ = false;
    int timeout_ms_;
    std::string pending_;  ///< bytes read after the last complete line
};

}  // namespace monoscan::io
