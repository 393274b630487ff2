#include "HeadlessBrowser.h"

#include <boost/beast/core.hpp>
#include <boost/beast/core/detail/base64.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/Asio.h"

namespace fetchworld::test {
namespace asio = boost::asio;
namespace beast = boost::beast;
using asio::ip::tcp;

struct HeadlessBrowser::Socket {
  asio::io_context io;
  beast::websocket::stream<tcp::socket> ws{io};
};

HeadlessBrowser::HeadlessBrowser() {
  char profile[] = "/tmp/fetchworld-chromium-XXXXXX";
  if (!mkdtemp(profile)) throw std::runtime_error("cannot make a browser profile folder");
  profile_ = profile;
  chromium_ = std::make_unique<ChildProcess>(std::vector<std::string>{
      "/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
      "--enable-unsafe-swiftshader", "--no-first-run", "--disable-extensions",
      "--disable-background-networking", "--user-data-dir=" + profile_, "--remote-debugging-port=0",
      "about:blank"});
  // Chromium says where its DevTools endpoint is on stderr (the child's log).
  const std::regex line("DevTools listening on ws://([0-9.]+):([0-9]+)(/devtools/browser/[^\\s]+)");
  std::smatch m;
  std::string log;
  for (int i = 0; i < 300; ++i) {
    std::ifstream in(chromium_->logPath());
    std::stringstream text;
    text << in.rdbuf();
    log = text.str();
    if (std::regex_search(log, m, line)) break;
    if (!chromium_->running()) throw std::runtime_error("chromium exited: " + log);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (m.empty()) throw std::runtime_error("chromium offered no DevTools endpoint: " + log);
  socket_ = std::make_unique<Socket>();
  tcp::resolver resolver(socket_->io);
  asio::connect(socket_->ws.next_layer(), resolver.resolve(m[1].str(), m[2].str()));
  socket_->ws.read_message_max(64u << 20);  // screenshots are large
  socket_->ws.handshake(m[1].str() + ":" + m[2].str(), m[3].str());
}

HeadlessBrowser::~HeadlessBrowser() {
  socket_.reset();
  chromium_.reset();
  std::error_code ec;
  std::filesystem::remove_all(profile_, ec);
}

nlohmann::json HeadlessBrowser::call(const std::string& method, nlohmann::json params,
                                     bool in_page) {
  const int id = next_id_++;
  nlohmann::json message = {{"id", id}, {"method", method}, {"params", std::move(params)}};
  if (in_page) message["sessionId"] = session_;
  socket_->ws.text(true);
  socket_->ws.write(asio::buffer(message.dump()));
  for (;;) {
    beast::flat_buffer buffer;
    socket_->ws.read(buffer);
    const auto reply = nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
    if (!reply.contains("id") || reply["id"] != id) continue;  // an event
    if (reply.contains("error")) {
      throw std::runtime_error(method + ": " + reply["error"].dump());
    }
    return reply["result"];
  }
}

void HeadlessBrowser::open(const std::string& url, int width, int height) {
  const auto target = call("Target.createTarget", {{"url", "about:blank"}}, false);
  session_ = call("Target.attachToTarget", {{"targetId", target["targetId"]}, {"flatten", true}},
                  false)["sessionId"];
  call("Emulation.setDeviceMetricsOverride",
       {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
  call("Page.enable", nlohmann::json::object());
  navigate(url);
}

void HeadlessBrowser::navigate(const std::string& url) {
  call("Page.navigate", {{"url", url}});
}

nlohmann::json HeadlessBrowser::evaluate(const std::string& expression) {
  const auto result =
      call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}});
  if (result.contains("exceptionDetails")) {
    throw std::runtime_error("JavaScript error in '" + expression +
                             "': " + result["exceptionDetails"].dump());
  }
  return result["result"].value("value", nlohmann::json());
}

bool HeadlessBrowser::waitFor(const std::string& expression, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(seconds));
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      const auto value = evaluate("Boolean(" + expression + ")");
      if (value.is_boolean() && value.get<bool>()) return true;
    } catch (const std::runtime_error&) {
      // Not yet defined while the page loads: ask again.
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

std::string HeadlessBrowser::screenshot() {
  const std::string base64 = call("Page.captureScreenshot", {{"format", "png"}})["data"];
  std::string bytes(beast::detail::base64::decoded_size(base64.size()), '\0');
  const auto used = beast::detail::base64::decode(bytes.data(), base64.data(), base64.size());
  bytes.resize(used.first);
  return bytes;
}

}  // namespace fetchworld::test
