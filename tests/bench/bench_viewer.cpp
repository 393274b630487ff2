// Benchmark of the viewer (not a test; scripts/bench-viewer): the page's
// frame rate in headless Chromium with the default world and with 100
// objects (drawing every display frame, ?continuous=1), and what one viewer costs the simulation at
// --speed max, measured with and without it in one run: once as the page in Chromium (whose
// software WebGL shares this machine's cores), once as the page's WebSocket
// stream alone (a JSON client that draws nothing).
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "HeadlessBrowser.h"
#include "ServerProcess.h"
#include "common/Client.h"
#include "simserver/world/WorldSpec.h"

using namespace fetchworld;
using namespace std::chrono_literals;
namespace asio = boost::asio;
namespace beast = boost::beast;

namespace {

// The default room with `extra` more small objects on a grid.
std::string worldWithObjects(int extra) {
  nlohmann::json world = nlohmann::json::parse(sim::defaultWorldJson());
  for (int i = 0; i < extra; ++i) {
    // A 10 x 10 grid in the quarter of the room that no avatar or object stands in.
    const double x = -4.4 + (i % 10) * 0.45, y = -4.4 + (i / 10) * 0.32;
    const int kind = i % 3;
    nlohmann::json o = {{"name", "extra-" + std::to_string(i)},
                        {"mass", 0.3},
                        {"colour", {0.2 + 0.07 * (i % 10), 0.5, 0.9 - 0.08 * (i / 10)}},
                        {"position", {x, y, 0.1}}};
    if (kind == 0) {
      o["shape"] = "sphere";
      o["radius"] = 0.08;
    } else if (kind == 1) {
      o["shape"] = "box";
      o["size"] = {0.15, 0.15, 0.15};
    } else {
      o["shape"] = "cylinder";
      o["radius"] = 0.07;
      o["length"] = 0.15;
    }
    world["objects"].push_back(o);
  }
  const std::string path = "/tmp/fetchworld-bench-viewer-world.json";
  std::ofstream(path) << world.dump(2);
  return path;
}

double pageFps(const std::vector<std::string>& server_args, double seconds) {
  test::ServerProcess server(server_args);
  const std::uint16_t port = server.httpPort();
  test::HeadlessBrowser browser;
  // Drawing every display frame: how fast it can draw, not how often it must.
  browser.open("http://127.0.0.1:" + std::to_string(port) + "/?continuous=1");
  if (!browser.waitFor("window.viewerStats && window.viewerStats.percepts > 3", 30)) {
    throw std::runtime_error("the page drew no percepts");
  }
  const double f0 = browser.evaluate("window.viewerStats.framesDrawn").get<double>();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const double f1 = browser.evaluate("window.viewerStats.framesDrawn").get<double>();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  server.stop();
  return (f1 - f0) / dt;
}

// Simulated frames a wall second, as a TCP observer sees the frame numbers go by.
double framesPerSecond(Client& observer, double seconds) {
  auto frameNow = [&] {
    std::uint64_t frame = 0;
    for (int i = 0; i < 50; ++i) {
      auto e = observer.receive(100ms);
      if (e && e->has_percept()) frame = e->percept().frame();
      if (frame) {
        // Drain what queued up, keeping the newest.
        while (auto more = observer.receive(0ms)) {
          if (more->has_percept()) frame = more->percept().frame();
        }
        return frame;
      }
    }
    return frame;
  };
  const std::uint64_t a = frameNow();
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t b = a;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(seconds)) {
    b = frameNow();
  }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(b - a) / dt;
}
}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10;
  try {
    const double fps_default = pageFps({"--http", "0"}, seconds);
    const double fps_100 = pageFps({"--http", "0", "--world", worldWithObjects(96)}, seconds);
    std::printf("page frame rate, default world (4 objects): %.1f fps (aim >= 60)\n", fps_default);
    std::printf("page frame rate, 100 objects:               %.1f fps (aim >= 30)\n", fps_100);

    test::ServerProcess server({"--http", "0", "--speed", "max"});
    const std::uint16_t port = server.httpPort();
    Client observer;  // the meter, there in every phase
    observer.connect("127.0.0.1", server.port());
    observer.hello(wire::ROLE_OBSERVER, "meter");
    // Phases without and with the viewer alternate, so that the machine's
    // drift falls on both alike; each cost is the median over the pairs.
    constexpr int kPairs = 5;
    const double phase = std::max(1.0, seconds / 3);
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::vector<double> stream_costs, page_costs, without;
    for (int i = 0; i < kPairs; ++i) {
      const double alone = framesPerSecond(observer, phase);
      without.push_back(alone);
      // The page's stream without a page: a WebSocket observer reading JSON.
      std::atomic<bool> done{false};
      std::thread reader([&] {
        asio::io_context io;
        beast::websocket::stream<asio::ip::tcp::socket> ws(io);
        asio::connect(ws.next_layer(),
                      asio::ip::tcp::resolver(io).resolve("127.0.0.1", std::to_string(port)));
        ws.handshake("127.0.0.1", "/ws");
        ws.text(true);
        ws.write(asio::buffer(std::string(
            R"({"protocolMajor":1,"hello":{"protocolMajor":1,"role":"ROLE_OBSERVER","name":"stream"}})")));
        while (!done) {
          beast::flat_buffer buffer;
          ws.read(buffer);
          const auto message = nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
          if (message.contains("error")) throw std::runtime_error(message.dump());
        }
      });
      std::this_thread::sleep_for(300ms);
      stream_costs.push_back(1 - framesPerSecond(observer, phase) / alone);
      done = true;
      reader.join();
    }
    {
      test::HeadlessBrowser browser;
      const std::string page = "http://127.0.0.1:" + std::to_string(port) + "/";
      browser.open("about:blank");
      for (int i = 0; i < kPairs; ++i) {
        const double alone = framesPerSecond(observer, phase);
        without.push_back(alone);
        browser.navigate(page);
        if (!browser.waitFor("window.viewerStats && window.viewerStats.percepts > 3", 30)) {
          throw std::runtime_error("the page drew no percepts");
        }
        page_costs.push_back(1 - framesPerSecond(observer, phase) / alone);
        browser.navigate("about:blank");
        std::this_thread::sleep_for(300ms);
      }
    }
    server.stop();
    std::printf(
        "simulation at --speed max without a viewer: %.0f frames/s (median of %d phases "
        "of %.1f s)\n",
        median(without), 2 * kPairs, phase);
    std::printf(
        "  cost of the page's WebSocket stream (JSON, no drawing): %.1f%% (aim < 5%%; "
        "median of %d pairs)\n",
        100 * median(stream_costs), kPairs);
    std::printf(
        "  cost of the page in headless Chromium (software WebGL on the same cores): "
        "%.1f%%\n",
        100 * median(page_costs));
  } catch (const std::exception& e) {
    std::cerr << "bench-viewer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
