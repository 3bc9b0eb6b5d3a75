#pragma once
// Runs a piece of a test in a forked child process: for what must not happen to the test process itself
// (a file size limit, a mount namespace, a signal, kill -9). The child reports a text back through a pipe.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

namespace spectramap::test {

struct ChildOutcome {
    int exitCode = -1;  // -1 when it died of a signal
    int signal = 0;
    std::string report;  // what the child wrote to its report pipe
};

// A running child: body(reportFd) runs in it and its return value is the exit code.
class Child {
  public:
    explicit Child(const std::function<int(int reportFd)>& body) {
        int fds[2];
        if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
        pid_ = ::fork();
        if (pid_ == 0) {
            ::close(fds[0]);
            int code = 99;
            try {
                code = body(fds[1]);
            } catch (const std::exception& e) {
                report(fds[1], std::string("unexpected exception: ") + e.what());
            }
            ::_exit(code);
        }
        ::close(fds[1]);
        readFd_ = fds[0];
    }
    ~Child() {
        if (pid_ > 0 && !reaped_) {
            ::kill(pid_, SIGKILL);
            wait();
        }
        if (readFd_ >= 0) ::close(readFd_);
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    pid_t pid() const { return pid_; }
    // Blocks until the child has written a line (the "ready" signal of a child that then waits).
    std::string readLine() {
        std::string line;
        char c = 0;
        while (::read(readFd_, &c, 1) == 1 && c != '\n') line += c;
        return line;
    }
    // Waits at most timeout for the child to end (then kills it: a hung child is a failure, not a hang).
    ChildOutcome wait(std::chrono::seconds timeout = std::chrono::seconds(120)) {
        ChildOutcome outcome;
        int status = 0;
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (::waitpid(pid_, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > deadline) {
                ADD_FAILURE() << "the child " << pid_ << " did not end in time";
                ::kill(pid_, SIGKILL);
                ::waitpid(pid_, &status, 0);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        reaped_ = true;
        char buffer[4096];
        for (ssize_t n; (n = ::read(readFd_, buffer, sizeof buffer)) > 0;) outcome.report.append(buffer, n);
        if (WIFEXITED(status)) outcome.exitCode = WEXITSTATUS(status);
        if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
        return outcome;
    }

    static void report(int fd, const std::string& text) {
        const std::string line = text + "\n";
        [[maybe_unused]] ssize_t n = ::write(fd, line.data(), line.size());
    }

  private:
    pid_t pid_ = -1;
    int readFd_ = -1;
    bool reaped_ = false;
};

inline ChildOutcome runInChild(const std::function<int(int reportFd)>& body) {
    Child child(body);
    return child.wait();
}

// Every staged file or folder left anywhere under dir (names .NAME.partial-PID-N...).
inline std::vector<std::string> partialFilesUnder(const std::filesystem::path& dir) {
    std::vector<std::string> found;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
         !ec && it != std::filesystem::end(it); it.increment(ec))
        if (it->path().filename().string().find(".partial") != std::string::npos)
            found.push_back(it->path().string());
    return found;
}

}  // namespace spectramap::test
