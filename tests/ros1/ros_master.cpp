#include "ros_master.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <stdexcept>

#include <ros/master.h>

namespace monoscan::ros_test {
namespace fs = std::filesystem;

int free_port() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        throw std::runtime_error("no free port");
    ::close(s);
    return ntohs(a.sin_port);
}

namespace {
[[noreturn]] void exec_into(const std::vector<std::string>& argv, const fs::path& log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::close(fd);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
}
}  // namespace

RosMaster::RosMaster(const fs::path& log_dir) {
    fs::create_directories(log_dir);
    const int port = free_port();
    uri_ = "http://127.0.0.1:" + std::to_string(port);
    ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::setenv("ROS_HOME", log_dir.c_str(), 1);
    ::setenv("ROS_LOG_DIR", log_dir.c_str(), 1);
    group_ = ::fork();
    if (group_ == 0) {
        ::setpgid(0, 0);
        exec_into({"roscore", "-p", std::to_string(port)}, log_dir / "roscore.log");
    }
    ::setpgid(group_, group_);  // also here: no race with the child's own call
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
    watchdog_ = ::fork();
    if (watchdog_ == 0) {
        // Reads until every writer is gone: this test process has ended, one way or another.
        ::close(pipe_fds[1]);
        char c;
        while (::read(pipe_fds[0], &c, 1) > 0) {
        }
        ::kill(-group_, SIGINT);
        ::usleep(1500 * 1000);
        ::kill(-group_, SIGKILL);
        ::_exit(0);
    }
    ::close(pipe_fds[0]);
    ::fcntl(pipe_fds[1], F_SETFD, FD_CLOEXEC);  // only this process holds the write end
    log_ = log_dir / "roscore.log";
}

void RosMaster::wait_until_up(double timeout_s) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!ros::master::check()) {
        if (std::chrono::steady_clock::now() > until)
            throw std::runtime_error("roscore did not answer at " + uri_ + " within " +
                                     std::to_string(timeout_s) + " s (see " + log_.string() + ")");
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

RosMaster::~RosMaster() {
    ::kill(-group_, SIGINT);
    for (int i = 0; i < 30; ++i) {
        if (::waitpid(group_, nullptr, WNOHANG) == group_) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(-group_, SIGKILL);
    ::waitpid(group_, nullptr, WNOHANG);
    ::kill(watchdog_, SIGKILL);
    ::waitpid(watchdog_, nullptr, 0);
}

pid_t RosMaster::spawn(const std::vector<std::string>& argv, const fs::path& log) const {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, group_);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        exec_into(argv, log);
    }
    ::setpgid(pid, group_);
    return pid;
}

int stop_process(pid_t pid, double timeout_s) {
    ::kill(pid, SIGINT);
    int status = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (::waitpid(pid, &status, WNOHANG) != pid) {
        if (std::chrono::steady_clock::now() > until) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status;
}

}  // namespace monoscan::ros_test
