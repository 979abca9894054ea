#include "io/fan_serial.hpp"

#include <cstdlib>
#include <string>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

TEST(SerialFan, WritesTheDutyCycleAndWithoutAnswerReportsNoAcknowledgement) {
    const auto dir = scratch_dir();
    SerialFan fan(dir / "tty.log", {}, 20);
    EXPECT_FALSE(fan.set_speed(100));  // a plain file never answers
    EXPECT_FALSE(fan.set_speed(0));
    EXPECT_EQ(read_text(dir / "tty.log"), "FAN 100\nFAN 0\n");
    EXPECT_THROW((void)fan.set_speed(-1), std::invalid_argument);
}

TEST(SerialFan, ReadsAcknowledgementsFromAReplyFile) {
    const auto dir = scratch_dir();
    write_text(dir / "reply.txt", "garbage\r\nOK 0\r\nOK 100\n");
    SerialFan fan(dir / "tty.log", dir / "reply.txt", 50);
    EXPECT_TRUE(fan.set_speed(0));
    EXPECT_TRUE(fan.set_speed(100));
    EXPECT_FALSE(fan.set_speed(0));  // no third answer
}

TEST(SerialFan, TalksToAFirmwareOnAPseudoTerminal) {
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(grantpt(master), 0);
    ASSERT_EQ(unlockpt(master), 0);
    const std::string slave = ptsname(master);
    {
        SerialFan fan(slave, {}, 2000);
        // The firmware: answer every command line with "OK <duty>".
        std::thread firmware([master] {
            std::string got;
            for (int lines = 0; lines < 2;) {
                pollfd p{master, POLLIN, 0};
                if (::poll(&p, 1, 2000) <= 0) return;
                char c = 0;
                if (::read(master, &c, 1) != 1) return;
                if (c != '\n') {
                    got.push_back(c);
                    continue;
                }
                const std::string answer = "OK " + got.substr(4) + "\n";
                if (::write(master, answer.data(), answer.size()) < 0) return;
                got.clear();
                ++lines;
            }
        });
        EXPECT_TRUE(fan.set_speed(100));
        EXPECT_TRUE(fan.set_speed(0));
        firmware.join();
    }
    ::close(master);
}

TEST(SerialFan, AMissingDeviceIsNamed) { EXPECT_THROW(SerialFan("/nonexistent-dir/tty"), Error); }

}  // namespace
}  // namespace monoscan::io
