// Load for measuring the viewer's cost (docs/viewer.md): `view_clients PORT READERS STALLED`
// connects READERS clients that read every frame and STALLED clients that never read, and
// returns when the server has closed every reading client (the run has ended).
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "ViewClient.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: view_clients PORT READERS STALLED\n";
    return 2;
  }
  const auto port = static_cast<unsigned short>(std::stoi(argv[1]));
  std::vector<std::unique_ptr<fovea::viewtest::StalledClient>> stalled;
  for (int i = 0; i < std::stoi(argv[3]); ++i)
    stalled.push_back(std::make_unique<fovea::viewtest::StalledClient>(port));
  std::vector<std::thread> readers;
  std::vector<std::uint64_t> messages(static_cast<std::size_t>(std::stoi(argv[2])), 0);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    readers.emplace_back([&, i] {
      try {
        fovea::viewtest::WsClient client(port);
        for (;;) {
          client.read(std::chrono::seconds(30));
          ++messages[i];
        }
      } catch (const std::exception&) {
        // The run has ended and closed the connection.
      }
    });
  }
  for (auto& t : readers) t.join();
  for (std::size_t i = 0; i < messages.size(); ++i) std::cout << "reader " << i << ": " << messages[i] << " messages\n";
}
