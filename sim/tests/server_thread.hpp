#pragma once

// A server of the tests: on free ports, quiet, run on its own thread for
// as long as the test holds it, stopped and joined when it goes.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "icp/sim/scenario.hpp"
#include "icp/sim/server.hpp"

namespace icp::sim::test_support {

/// Free ports, quiet, synchronous unless told otherwise, waiting for
/// `wait_clients` clients.
inline ServerOptions test_options(int wait_clients, int connect_timeout_ms, bool sync = true) {
  ServerOptions opt;
  opt.player_port = 0;
  opt.trainer_port = 0;
  opt.sync = sync;
  opt.quiet = true;
  opt.wait_clients = wait_clients;
  opt.connect_timeout_ms = connect_timeout_ms;
  return opt;
}

class ServerThread {
 public:
  ServerThread(const ServerOptions& opt, const protocol::ServerParams& sp, const char* json)
      : server_(std::make_unique<Server>(opt, sp, parse_scenario(json, "t"))),
        loop_([this] { rc_ = server_->run(stop_); }) {}
  ServerThread(const ServerThread&) = delete;
  ServerThread& operator=(const ServerThread&) = delete;
  ~ServerThread() { stop(); }

  Server& server() { return *server_; }
  Server* operator->() { return server_.get(); }

  /// Stops the run (if it is still going), waits for it, and gives its
  /// exit code.
  int stop() {
    stop_ = true;
    if (loop_.joinable()) loop_.join();
    return rc_;
  }

 private:
  std::unique_ptr<Server> server_;
  std::atomic<bool> stop_{false};
  int rc_ = -1;
  std::thread loop_;
};

}  // namespace icp::sim::test_support
