#include "icp/protocol/udp_client.hpp"

#include <cerrno>
#include <system_error>

namespace icp::protocol {

UdpClient::UdpClient(const std::string& host, std::uint16_t port)
    : socket_("0.0.0.0", 0), server_(make_endpoint(host, port)) {}

void UdpClient::send(std::string_view text) const {
  if (!socket_.send_to(server_, text)) {
    throw std::system_error(errno, std::generic_category(), "sendto " + server_.to_string());
  }
}

std::optional<std::string> UdpClient::receive(int timeout_ms, bool adopt_sender) {
  if (!socket_.wait_readable(timeout_ms)) return std::nullopt;
  auto d = socket_.receive();
  if (!d) return std::nullopt;
  if (adopt_sender) server_ = d->from;
  while (!d->text.empty() && d->text.back() == '\0') d->text.pop_back();
  return std::move(d->text);
}

}  // namespace icp::protocol
