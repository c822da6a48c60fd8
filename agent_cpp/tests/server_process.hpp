#pragma once

// Test helper: runs the project's soccer server (icp_server) as a child
// process on free ports, synchronous (or real-time), without noise, and parses its
// "icp_server listening player=P trainer=T" line.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace icp::agent::testing {

class ServerProcess {
 public:
  /// `sync` false: real-time mode (100 ms cycles); `noise` true: the server's motion noise.
  ServerProcess(const std::string& exe, const std::string& scenario, int seed = 1, bool sync = true,
                bool noise = false) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      const std::string seed_s = std::to_string(seed);
      std::vector<const char*> argv = {exe.c_str(),
                                       "--port",
                                       "0",
                                       "--trainer-port",
                                       "0",
                                       "--noise",
                                       noise ? "on" : "off",
                                       "--seed",
                                       seed_s.c_str(),
                                       "--quiet",
                                       "--scenario",
                                       scenario.c_str()};
      if (sync) argv.push_back("--sync");
      argv.push_back(nullptr);
      execv(exe.c_str(), const_cast<char* const*>(argv.data()));
      std::perror("execv icp_server");
      _exit(127);
    }
    close(fds[1]);
    out_ = fdopen(fds[0], "r");
    char line[256] = {};
    if (out_ == nullptr || std::fgets(line, sizeof line, out_) == nullptr)
      throw std::runtime_error("icp_server did not start: " + exe);
    if (std::sscanf(line, "icp_server listening player=%d", &port_) != 1)
      throw std::runtime_error(std::string("unexpected first line from icp_server: ") + line);
  }
  ~ServerProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    if (out_ != nullptr) std::fclose(out_);
  }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int player_port() const { return port_; }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  int port_ = 0;
};

}  // namespace icp::agent::testing
