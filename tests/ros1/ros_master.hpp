#pragma once
// A real roscore for the tests of this process: on a free port, ROS_MASTER_URI (and ROS_HOME /
// ROS_LOG_DIR, so nothing lands in ~/.ros) set for this process and its children only, in a
// process group of its own that the processes the test starts join. A watchdog process kills
// that group when this process ends, however it ends (a failed assertion, a crash, a kill), so
// no roscore outlives its test.

#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace monoscan::ros_test {

/// A free TCP port on the loopback interface (bound and released).
int free_port();

class RosMaster {
  public:
    /// Starts roscore with its output in `log_dir`/roscore.log and sets the environment; call
    /// ros::init after this (it reads ROS_MASTER_URI), then wait_until_up.
    explicit RosMaster(const std::filesystem::path& log_dir);
    ~RosMaster();  ///< kills the group: roscore, rosmaster, rosout and every started process
    RosMaster(const RosMaster&) = delete;
    RosMaster& operator=(const RosMaster&) = delete;

    /// Throws std::runtime_error when the master does not answer within `timeout_s`.
    void wait_until_up(double timeout_s) const;
    const std::string& uri() const { return uri_; }
    /// Starts `argv` in the master's process group with stdout and stderr into `log`.
    pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) const;

  private:
    pid_t group_ = -1, watchdog_ = -1;
    std::string uri_;
    std::filesystem::path log_;
};

/// Sends SIGINT to `pid` and waits up to `timeout_s` for it to end (then SIGKILL). Returns its
/// exit status as waitpid gives it.
int stop_process(pid_t pid, double timeout_s);

}  // namespace monoscan::ros_test
