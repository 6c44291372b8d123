#pragma once
// Starting the real argusd and argus binaries from integration tests: fork/exec with stdout and
// stderr redirected to files, so a test can wait for a log line and show the log on failure.
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace argus::testing {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stdout_path,
               const std::filesystem::path& stderr_path)
      : stdout_path_(stdout_path), stderr_path_(stderr_path) {
    pid_ = ::fork();
    if (pid_ < 0) {
      throw std::runtime_error("fork failed");
    }
    if (pid_ == 0) {
      std::FILE* out = std::freopen(stdout_path.c_str(), "w", stdout);
      std::FILE* err = std::freopen(stderr_path.c_str(), "w", stderr);
      if (out == nullptr || err == nullptr) {
        ::_exit(126);
      }
      std::vector<char*> args;
      for (const auto& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
      }
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }

  // Exit code (128+signal when killed by a signal), or nullopt when still running at the timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exit_code_) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        return std::nullopt;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_code_;
  }

  void signal(int signo) const { ::kill(pid_, signo); }
  // The child's pid (the program itself when started through env(1), which execs it).
  pid_t pid() const { return pid_; }
  bool running() { return !wait(std::chrono::milliseconds(0)).has_value(); }

  // Waits until `text` appears in the child's stderr (where argusd logs).
  bool wait_for_log(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (read_file(stderr_path_).find(text) != std::string::npos) {
        return true;
      }
      if (!running()) {
        return read_file(stderr_path_).find(text) != std::string::npos;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  std::string stdout_text() const { return read_file(stdout_path_); }
  std::string stderr_text() const { return read_file(stderr_path_); }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::filesystem::path stdout_path_;
  std::filesystem::path stderr_path_;
};

// Runs a command to completion; returns its exit code (or -1 after the timeout, killed).
inline int run_command(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                       const std::string& name, std::chrono::milliseconds timeout,
                       std::string* stdout_text = nullptr, std::string* stderr_text = nullptr) {
  ChildProcess child(argv, dir / (name + ".out"), dir / (name + ".err"));
  const auto code = child.wait(timeout);
  if (stdout_text != nullptr) *stdout_text = child.stdout_text();
  if (stderr_text != nullptr) *stderr_text = child.stderr_text();
  return code.value_or(-1);
}

}  // namespace argus::testing
