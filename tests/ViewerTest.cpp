// The HTTP side of simserver (--http): its static files, its WebSocket
// clients, what bad input does to it, and the page in a real browser
// (Debian's headless Chromium). Real processes and sockets throughout.
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "HeadlessBrowser.h"
#include "PngImage.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Asio.h"
#include "common/Client.h"
#include "simserver/http/StaticFiles.h"

using namespace fetchworld;
using namespace std::chrono_literals;
using test::ServerProcess;
namespace asio = boost::asio;
namespace beast = boost::beast;
using asio::ip::tcp;

namespace {

// Sends raw bytes and returns all the server answers until it closes (or 3 s).
std::string rawHttp(std::uint16_t port, const std::string& request) {
  asio::io_context io;
  tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  asio::write(socket, asio::buffer(request));
  std::string answer;
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  socket.non_blocking(true);
  while (std::chrono::steady_clock::now() < deadline) {
    char buf[65536];
    boost::system::error_code ec;
    const std::size_t n = socket.read_some(asio::buffer(buf), ec);
    if (ec == asio::error::would_block) {
      std::this_thread::sleep_for(5ms);
      continue;
    }
    if (ec) break;
    answer.append(buf, n);
  }
  return answer;
}

std::string get(std::uint16_t port, const std::string& target) {
  return rawHttp(port, "GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
}

// A WebSocket client speaking the server's Envelopes as JSON, as the page does.
class JsonSocket {
 public:
  explicit JsonSocket(std::uint16_t port) {
    asio::connect(ws_.next_layer(), tcp::resolver(io_).resolve("127.0.0.1", std::to_string(port)));
    ws_.handshake("127.0.0.1", "/ws");
    // A read that waits 20 s has failed: a test must end, not hang.
    const timeval wait{20, 0};
    ::setsockopt(ws_.next_layer().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  }
  // False when the server closed the socket before the message was written.
  bool sendText(const std::string& text) {
    ws_.text(true);
    boost::system::error_code ec;
    ws_.write(asio::buffer(text), ec);
    return !ec;
  }
  void send(const nlohmann::json& envelope) { REQUIRE(sendText(envelope.dump())); }
  // The next message, or null when the server closed the socket.
  nlohmann::json receive() {
    beast::flat_buffer buffer;
    boost::system::error_code ec;
    ws_.read(buffer, ec);
    if (ec) return nullptr;
    return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
  }
  // The next message that has `key` (skipping percepts and the like).
  nlohmann::json receiveWith(const std::string& key) {
    for (int i = 0; i < 500; ++i) {
      const auto m = receive();
      if (m.is_null() || m.contains(key)) return m;
    }
    return nullptr;
  }

 private:
  asio::io_context io_;
  beast::websocket::stream<tcp::socket> ws_{io_};
};

nlohmann::json hello(const std::string& role, const std::string& token = "") {
  return {
      {"protocolMajor", 1},
      {"hello",
       {{"protocolMajor", 1}, {"role", role}, {"name", "ws"}, {"options", {{"token", token}}}}}};
}

// A Mind sent as an agent or the teacher publishes one.
void publish(Client& client, const wire::Mind& mind) {
  wire::Envelope e;
  e.set_protocol_major(1);
  *e.mutable_mind() = mind;
  client.sendEnvelope(e);
}

std::string writeToken(const std::string& secret) {
  const std::string path = "/tmp/fetchworld-viewer-token-" + std::to_string(getpid());
  std::ofstream(path) << secret << "\n";
  return path;
}

}  // namespace

TEST_CASE("StaticFiles maps URL paths into its folders and nowhere else", "[viewer]") {
  namespace fs = std::filesystem;
  const fs::path root =
      fs::temp_directory_path() / ("fetchworld-static-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "page" / "sub");
  fs::create_directories(root / "lib");
  std::ofstream(root / "page" / "index.html") << "<html>";
  std::ofstream(root / "page" / "sub" / "a.js") << "x";
  std::ofstream(root / "page" / ".secret") << "no";
  std::ofstream(root / "outside.txt") << "no";
  std::ofstream(root / "lib" / "three.min.js") << "three";
  fs::create_symlink(root / "outside.txt", root / "page" / "link.txt");
  sim::StaticFiles files({{"/", (root / "page").string()}, {"/three/", (root / "lib").string()}});
  using R = sim::StaticFiles::Refusal;
  auto found = [&](const std::string& target) {
    const auto r = files.resolve(target);
    return std::holds_alternative<sim::StaticFiles::Found>(r)
               ? std::get<sim::StaticFiles::Found>(r).path
               : std::string();
  };
  auto refused = [&](const std::string& target) {
    const auto r = files.resolve(target);
    return std::holds_alternative<R>(r) ? std::get<R>(r) : static_cast<R>(-1);
  };
  CHECK(found("/") == (root / "page" / "index.html").string());
  CHECK(found("/?token=x#y") == (root / "page" / "index.html").string());
  CHECK(found("/sub/a.js") == (root / "page" / "sub" / "a.js").string());
  CHECK(found("/sub/%61.js") == (root / "page" / "sub" / "a.js").string());
  CHECK(found("/three/three.min.js") == (root / "lib" / "three.min.js").string());
  CHECK(std::get<sim::StaticFiles::Found>(files.resolve("/sub/a.js")).content_type ==
        "text/javascript; charset=utf-8");
  CHECK(refused("/../outside.txt") == R::kForbidden);
  CHECK(refused("/sub/../../outside.txt") == R::kForbidden);
  CHECK(refused("/%2e%2e/outside.txt") == R::kForbidden);
  CHECK(refused("/sub%2f..%2f..%2foutside.txt") == R::kForbidden);
  CHECK(refused("/.secret") == R::kForbidden);
  CHECK(refused("/link.txt") == R::kForbidden);  // a symlink out of the folder
  CHECK(refused("/a%zz") == R::kForbidden);
  CHECK(refused("/a%00b") == R::kForbidden);
  CHECK(refused("relative") == R::kForbidden);
  CHECK(refused("/missing.js") == R::kNotFound);
  CHECK(refused("/sub") == R::kNotFound);  // a folder is not a file
  CHECK(sim::percentDecode("a%20b%41") == std::optional<std::string>("a bA"));
  CHECK(sim::percentDecode("%4") == std::nullopt);
  fs::remove_all(root);
}

TEST_CASE("simserver --http serves the page and three.js, and nothing outside them",
          "[viewer][integration]") {
  ServerProcess server({"--http", "0"});
  const std::uint16_t port = server.httpPort();
  const std::string page = get(port, "/");
  CHECK_THAT(page, Catch::StartsWith("HTTP/1.1 200 OK"));
  CHECK_THAT(page, Catch::Contains("text/html"));
  CHECK_THAT(page, Catch::Contains("viewer.js"));
  const std::string script = get(port, "/viewer.js");
  CHECK_THAT(script, Catch::Contains("new WebSocket"));
  // Nothing from the network: every script and style is served from here.
  for (const auto& text : {page, script, get(port, "/viewer.css")}) {
    CHECK_THAT(text, !Catch::Contains("http://") && !Catch::Contains("https://"));
  }
  CHECK_THAT(get(port, "/three/three.min.js"), Catch::StartsWith("HTTP/1.1 200 OK"));
  CHECK_THAT(get(port, "/three/examples/js/controls/OrbitControls.js"),
             Catch::StartsWith("HTTP/1.1 200 OK"));
  CHECK_THAT(get(port, "/../../etc/passwd"), Catch::StartsWith("HTTP/1.1 403"));
  CHECK_THAT(get(port, "/three/../../../../etc/passwd"), Catch::StartsWith("HTTP/1.1 403"));
  CHECK_THAT(get(port, "/%2e%2e/%2e%2e/etc/passwd"), Catch::StartsWith("HTTP/1.1 403"));
  CHECK_THAT(get(port, "/no-such-file.js"), Catch::StartsWith("HTTP/1.1 404"));
  CHECK_THAT(rawHttp(port,
                     "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nConnection: "
                     "close\r\n\r\n"),
             Catch::StartsWith("HTTP/1.1 405"));
  const std::string head =
      rawHttp(port, "HEAD /viewer.js HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  CHECK_THAT(head, Catch::StartsWith("HTTP/1.1 200 OK"));
  CHECK_THAT(head, !Catch::Contains("new WebSocket"));
  CHECK(server.stop() == 0);
}

TEST_CASE("bad HTTP or WebSocket input closes only that connection", "[viewer][integration]") {
  ServerProcess server({"--http", "0", "--hello-timeout", "1"});
  const std::uint16_t port = server.httpPort();
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  auto perceptsArrive = [&] {
    int percepts = 0;
    for (int i = 0; i < 50 && percepts < 3; ++i) {
      auto e = agent.receive(200ms);
      if (e && e->has_percept()) ++percepts;
    }
    return percepts >= 3;
  };
  CHECK(perceptsArrive());

  CHECK_THAT(rawHttp(port, "GARBAGE\r\n\r\n"), Catch::StartsWith("HTTP/1.1 400"));
  CHECK_THAT(
      rawHttp(port, "GET / HTTP/1.1\r\nHost: x\r\nX: " + std::string(40000, 'a') + "\r\n\r\n"),
      Catch::StartsWith("HTTP/1.1 400"));
  CHECK(rawHttp(port, std::string("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03", 11)) != "");
  // A WebSocket upgrade anywhere but /ws.
  CHECK_THAT(rawHttp(port,
                     "GET /elsewhere HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\n"
                     "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                     "Sec-WebSocket-Version: 13\r\n\r\n"),
             Catch::StartsWith("HTTP/1.1 404"));
  {
    JsonSocket ws(port);
    REQUIRE(ws.sendText("this is not JSON"));
    const auto error = ws.receiveWith("error");
    REQUIRE(error.is_object());
    CHECK(error["error"]["code"] == "ERROR_BAD_FRAME");
    CHECK(error["error"]["fatal"] == true);
    CHECK(ws.receive().is_null());  // and the socket is closed
  }
  {
    JsonSocket ws(port);
    ws.send(nlohmann::json{{"command", {{"wait", nlohmann::json::object()}}}});
    const auto error = ws.receiveWith("error");
    REQUIRE(error.is_object());
    CHECK(error["error"]["code"] == "ERROR_NOT_WELCOMED");
    // It greeted no one: --hello-timeout closes it as a silent one.
    const auto timeout = ws.receiveWith("error");
    REQUIRE(timeout.is_object());
    CHECK(timeout["error"]["code"] == "ERROR_TIMEOUT");
  }
  {
    JsonSocket ws(port);
    // Over the 64 KiB a frame before the Hello may have: closed, maybe before it is all written.
    ws.sendText(std::string(200000, 'x'));
    CHECK(ws.receive().is_null());
  }
  CHECK(perceptsArrive());
  CHECK(server.stop() == 0);
}

TEST_CASE("a WebSocket client is an observer or the teacher, with the checks of a TCP one",
          "[viewer][integration]") {
  const std::string token = writeToken("viewer-secret");
  ServerProcess server({"--http", "0", "--teacher-token-file", token});
  const std::uint16_t port = server.httpPort();
  {
    JsonSocket observer(port);
    observer.send(hello("ROLE_OBSERVER"));
    const auto welcome = observer.receiveWith("welcome");
    REQUIRE(welcome.is_object());
    CHECK(welcome["welcome"]["world"]["name"] == "fetch-room");
    const auto percept = observer.receiveWith("percept");
    REQUIRE(percept.is_object());
    bool ball = false;
    for (const auto& o : percept["percept"]["objects"]) ball = ball || o["id"] == "ball";
    CHECK(ball);
    observer.send(nlohmann::json{{"requestId", "7"},
                                 {"command", {{"reward", {{"agent", "dog"}, {"value", 1}}}}}});
    const auto reply = observer.receiveWith("reply");
    REQUIRE(reply.is_object());
    CHECK(reply["requestId"] == "7");
    CHECK(reply["reply"]["code"] == "REJECT_NOT_ALLOWED");
  }
  {
    JsonSocket impostor(port);
    impostor.send(hello("ROLE_TEACHER", "wrong"));
    const auto error = impostor.receiveWith("error");
    REQUIRE(error.is_object());
    CHECK(error["error"]["code"] == "ERROR_UNAUTHORIZED");
  }
  JsonSocket teacher(port);
  teacher.send(hello("ROLE_TEACHER", "viewer-secret"));
  const auto welcome = teacher.receiveWith("welcome");
  REQUIRE(welcome.is_object());
  std::string dog;
  for (const auto& a : welcome["welcome"]["world"]["avatars"]) {
    if (a.value("role", "") == "ROLE_AGENT") dog = a["name"];
  }
  teacher.send(nlohmann::json{{"requestId", "8"},
                              {"command", {{"reward", {{"agent", dog}, {"value", 1e300}}}}}});
  auto reply = teacher.receiveWith("reply");
  CHECK(reply["reply"]["code"] == "REJECT_BAD_ARGUMENT");
  teacher.send(nlohmann::json{{"requestId", "9"},
                              {"command", {{"reward", {{"agent", dog}, {"value", -1}}}}}});
  reply = teacher.receiveWith("reply");
  CHECK(reply["reply"]["accepted"] == true);
  CHECK(server.stop() == 0);
  std::remove(token.c_str());
}

TEST_CASE("the page draws the world in a real browser, and its reward button reaches the world",
          "[viewer][browser][integration]") {
  const std::string token = writeToken("browser-secret");
  ServerProcess server({"--http", "0", "--teacher-token-file", token});
  const std::uint16_t port = server.httpPort();
  Client watcher;  // a TCP observer: what reaches the world
  watcher.connect("127.0.0.1", server.port());
  const wire::Welcome welcome = watcher.hello(wire::ROLE_OBSERVER, "watcher");
  std::string teacher_avatar;
  for (const auto& a : welcome.world().avatars()) {
    if (a.role() == wire::ROLE_TEACHER) teacher_avatar = a.name();
  }

  test::HeadlessBrowser browser;
  browser.open("http://127.0.0.1:" + std::to_string(port) + "/?token=browser-secret", 1200, 700);
  REQUIRE(
      browser.waitFor("window.viewerStats && window.viewerStats.percepts >= 5 && "
                      "objects.has('ball') && window.viewerStats.framesDrawn >= 5",
                      30));
  // Where the ball is on the screen, as the page's camera projects it.
  const auto where = browser.evaluate(
      "(() => { const v = objects.get('ball').mesh.position.clone().project(camera);"
      " const r = renderer.domElement.getBoundingClientRect();"
      " return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height]; })()");
  const std::string png = browser.screenshot();
  const test::PngImage image(png);
  CHECK(image.width() == 1200);
  const int bx = static_cast<int>(where[0].get<double>()),
            by = static_cast<int>(where[1].get<double>());
  INFO("the ball is drawn at " << bx << ", " << by);
  int red = 0, total = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const test::Rgb p = image.at(bx + dx, by + dy);
      ++total;
      // The ball is red (0.9, 0.1, 0.1) under the page's lights.
      if (p.r > 100 && p.r > 2 * p.g && p.r > 2 * p.b) ++red;
    }
  }
  CHECK(red >= total * 2 / 3);
  // And away from the ball, the floor is not red.
  const test::Rgb floor = image.at(bx + 60, by + 60);
  CHECK_FALSE((floor.r > 100 && floor.r > 2 * floor.g));

  // An agent that has learned fetch (scripts/demo's saved knowledge): it plans a fetch
  // once it sees the ball. Started after the screenshot, so the ball lies where it was drawn.
  test::ChildProcess agentd({FETCHWORLD_AGENTD_EXE, "--port", std::to_string(server.port()),
                             "--load", FETCHWORLD_TEST_DATA_DIR "/fetch-learned-kb.scm",
                             "--mind-rate", "5"});
  REQUIRE(browser.waitFor("!document.getElementById('console-actions').hidden", 10));
  browser.evaluate("document.getElementById('reward').click()");
  bool rewarded = false;
  for (int i = 0; i < 100 && !rewarded; ++i) {
    auto e = watcher.receive(100ms);
    if (!e || !e->has_percept()) continue;
    for (const auto& event : e->percept().events()) {
      if (event.kind() == wire::WorldEvent::REWARDED && event.actor() == teacher_avatar &&
          event.value() == 1) {
        rewarded = true;
      }
    }
  }
  CHECK(rewarded);
  CHECK(browser.waitFor("document.getElementById('rewards').textContent === '1'", 5));

  // The agent's mind: published by agentd, relayed by the server, shown by the page.
  CHECK(browser.waitFor("document.getElementById('mind-agent').textContent.includes('dog:')", 10));
  CHECK(browser.waitFor("document.getElementById('beliefs').textContent.includes('Reward')", 10));
  // It sees the ball (named anew, ball-2: nothing says it is the ball-1 of
  // the saved knowledge) and plans from what it knows of balls: the page
  // shows the plan, its running step, the implication it rests on and its proof tree.
  const bool planned = browser.waitFor(
      "document.getElementById('plan').textContent.includes('try lift ball-2')", 20);
  INFO(browser.evaluate("document.getElementById('side').innerText").get<std::string>());
  CHECK(planned);
  CHECK(browser.waitFor("document.querySelector('#plan li.running') !== null", 5));
  CHECK(browser.evaluate("document.getElementById('rests-on').textContent")
            .get<std::string>()
            .find("Reward") != std::string::npos);
  CHECK(browser.evaluate("document.getElementById('proof').textContent")
            .get<std::string>()
            .find("KindInstantiationRule") != std::string::npos);
  // The page as a person sees it now (docs/viewer.md's picture is one of these).
  std::ofstream(std::string(FETCHWORLD_BUILD_DIR) + "/viewer-screenshot.png", std::ios::binary)
      << browser.screenshot();
  CHECK(server.stop() == 0);
  std::remove(token.c_str());
}

TEST_CASE("a Mind from an agent reaches teachers and observers once, and later observers too",
          "[viewer][integration]") {
  ServerProcess server;
  Client agent, early;
  agent.connect("127.0.0.1", server.port());
  const wire::Welcome welcome = agent.hello(wire::ROLE_AGENT, "agent");
  early.connect("127.0.0.1", server.port());
  early.hello(wire::ROLE_OBSERVER, "early");
  wire::Envelope envelope;
  envelope.set_protocol_major(1);
  envelope.mutable_mind()->set_summary("thinking");
  envelope.mutable_mind()->add_plan("try goto ball-1");
  envelope.mutable_mind()->set_avatar("someone else");  // the server says whose it is
  agent.sendEnvelope(envelope);
  // The minds an observer's next few percepts carry.
  auto mindsSeen = [](Client& c, int percepts) {
    std::vector<wire::Mind> minds;
    for (int i = 0; i < 200 && percepts > 0; ++i) {
      auto e = c.receive(100ms);
      if (!e || !e->has_percept()) continue;
      --percepts;
      for (const auto& m : e->percept().minds()) minds.push_back(m);
    }
    return minds;
  };
  const auto first = mindsSeen(early, 5);
  REQUIRE(first.size() == 1);
  CHECK(first[0].avatar() == welcome.avatar());
  CHECK(first[0].role() == wire::ROLE_AGENT);
  CHECK(first[0].summary() == "thinking");
  CHECK(first[0].plan(0) == "try goto ball-1");
  CHECK(mindsSeen(early, 3).empty());  // once, not in every percept

  Client late;
  late.connect("127.0.0.1", server.port());
  late.hello(wire::ROLE_OBSERVER, "late");
  const auto joined = mindsSeen(late, 2);
  REQUIRE(joined.size() == 1);
  CHECK(joined[0].summary() == "thinking");

  // An observer has no mind to publish; a huge Mind is refused; neither is fatal.
  early.sendEnvelope(envelope);
  bool refused = false;
  for (int i = 0; i < 50 && !refused; ++i) {
    auto e = early.receive(100ms);
    refused = e && e->has_error() && e->error().code() == wire::ERROR_UNEXPECTED_MESSAGE &&
              !e->error().fatal();
  }
  CHECK(refused);
  envelope.mutable_mind()->set_proof(std::string(70000, 'p'));
  agent.sendEnvelope(envelope);
  refused = false;
  int percepts = 0;
  for (int i = 0; i < 100 && (percepts < 3 || !refused); ++i) {
    auto e = agent.receive(100ms);
    if (e && e->has_error()) {
      INFO(e->error().message());
      refused = e->error().code() == wire::ERROR_FRAME_TOO_LARGE && !e->error().fatal();
    }
    if (e && e->has_percept()) {
      ++percepts;
      CHECK(e->percept().minds().empty());  // agents do not read minds
    }
  }
  CHECK(refused);
  CHECK(percepts >= 3);
  // When the agent leaves, those who watch learn that its mind is gone.
  agent.close();
  const auto gone = mindsSeen(late, 5);
  REQUIRE(gone.size() == 1);
  CHECK(gone[0].summary() == "disconnected");
  CHECK(server.stop() == 0);
}

TEST_CASE("a page paced to 30 percepts a second still sees every world event once, in order",
          "[viewer][integration][conflation]") {
  ServerProcess server({"--speed", "max", "--http", "0"});
  JsonSocket page(server.httpPort());
  page.send(hello("ROLE_OBSERVER"));
  REQUIRE(page.receiveWith("welcome").is_object());
  constexpr int kCount = 30;
  // The world runs thousands of frames a second, the page gets 30 of them:
  // every other percept is dropped, what happened in it carried.
  // (A jthread: joined however the test ends, so that a failed check does not
  // abort the test process and leave its server running.)
  std::jthread teacher_thread([port = server.port()] {
    Client teacher;
    teacher.connect("127.0.0.1", port);
    teacher.hello(wire::ROLE_TEACHER, "teacher");
    for (int i = 1; i <= kCount + 1; ++i) {
      wire::Command say;
      say.mutable_say()->set_text(i <= kCount ? "w" + std::to_string(i) : "end");
      teacher.send(say);
      while (teacher.receive(0ms)) {
      }
      std::this_thread::sleep_for(30ms);
    }
  });
  std::vector<std::string> said;
  std::uint64_t conflated = 0;
  std::optional<std::uint64_t> last_frame;
  bool gaps_accounted = true, ended = false;
  for (int i = 0; i < 2000 && !ended; ++i) {
    const auto m = page.receive();
    REQUIRE_FALSE(m.is_null());
    if (!m.contains("percept")) continue;
    const auto& p = m["percept"];
    const std::uint64_t frame = std::stoull(p.value("frame", std::string("0")));
    const std::uint64_t merged = p.value("framesConflated", std::uint64_t{0});
    // (A page that joins before the world's first step is sent frame 0.)
    if (last_frame && frame != *last_frame + 1 + merged) gaps_accounted = false;
    last_frame = frame;
    conflated += merged;
    for (const auto& e : p.value("events", nlohmann::json::array())) {
      if (e.value("kind", "") != "SAID" || e.value("actor", "") != "teacher") continue;
      if (e["text"] == "end") ended = true;
      if (e["text"] != "end") said.push_back(e["text"]);
    }
  }
  teacher_thread.join();
  REQUIRE(ended);
  CHECK(conflated > 0);
  CHECK(gaps_accounted);
  std::vector<std::string> expected;
  for (int i = 1; i <= kCount; ++i) expected.push_back("w" + std::to_string(i));
  CHECK(said == expected);
}

TEST_CASE("connections holding half a request cannot keep the page or a WebSocket from others",
          "[viewer][integration]") {
  ServerProcess server({"--http", "0"});
  const std::uint16_t port = server.httpPort();
  asio::io_context io;
  std::vector<std::unique_ptr<tcp::socket>> crowd;
  auto holdHalfRequests = [&](int n) {
    for (int i = 0; i < n; ++i) {
      auto s = std::make_unique<tcp::socket>(io);
      s->connect({asio::ip::make_address("127.0.0.1"), port});
      asio::write(*s, asio::buffer(std::string("GET / HTTP/1.1\r\nHost: x\r\nX-Slow: ")));
      crowd.push_back(std::move(s));
    }
    std::this_thread::sleep_for(300ms);
  };
  // The memory of 4 MB of empty header lines is not kept: a 400 at the limit.
  const auto rss = [&] {
    std::ifstream status("/proc/" + std::to_string(server.pid()) + "/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    }
    return 0L;
  };
  const long before = rss();
  std::string lines;
  for (int i = 0; i < 1000000; ++i) lines += "X:\r\n";
  tcp::socket s(io);
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  boost::system::error_code ec;
  asio::write(s, asio::buffer("GET / HTTP/1.1\r\nHost: x\r\n" + lines + "\r\n"), ec);
  std::array<char, 64> answer{};
  const std::size_t n = s.read_some(asio::buffer(answer), ec);
  CHECK_THAT(std::string(answer.data(), n), Catch::StartsWith("HTTP/1.1 400"));
  CHECK(rss() - before < 32 * 1024);  // kB
  // More than every HTTP slot (64), then as many again, as a crowd that reconnects would.
  for (int round = 0; round < 2; ++round) {
    holdHalfRequests(70);
    CHECK_THAT(get(port, "/"), Catch::StartsWith("HTTP/1.1 200"));
    JsonSocket page(port);
    page.send(hello("ROLE_OBSERVER"));
    CHECK(page.receiveWith("welcome").is_object());
  }
  CHECK(server.stop() == 0);
}

TEST_CASE("the teacher's avatar is free as soon as the page that held it goes",
          "[viewer][integration]") {
  ServerProcess server({"--http", "0"});
  const std::uint16_t port = server.httpPort();
  const auto start = std::chrono::steady_clock::now();
  for (int reload = 0; reload < 3; ++reload) {
    // A page reloaded: its socket closed, a new one at once.
    JsonSocket page(port);
    page.send(hello("ROLE_TEACHER"));
    const auto answer = page.receiveWith("welcome");
    REQUIRE(answer.is_object());
    CHECK(answer.contains("welcome"));
    REQUIRE(page.receiveWith("percept").is_object());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 2);
}

TEST_CASE("a page whose teacher's place is taken watches, says so, and teaches once it is free",
          "[viewer][browser][integration]") {
  const std::string token = writeToken("page-secret");
  ServerProcess server({"--http", "0", "--teacher-token-file", token});
  const std::uint16_t port = server.httpPort();
  test::HeadlessBrowser browser;
  // teacher-bot, say, holds the teacher's avatar.
  auto bot = std::make_unique<Client>();
  bot->connect("127.0.0.1", server.port());
  wire::HelloOptions o;
  o.set_token("page-secret");
  bot->hello(wire::ROLE_TEACHER, "teacher-bot", o);
  browser.open("http://127.0.0.1:" + std::to_string(port) + "/?token=page-secret", 1000, 600);
  // It watches the world (once it retried forever and showed none), and says why.
  CHECK(
      browser.waitFor("window.viewerStats.percepts >= 5 && objects.has('ball') && "
                      "document.getElementById('status').textContent"
                      ".includes('another client is the teacher; watching')",
                      30));
  CHECK(browser.evaluate("document.getElementById('console-actions').hidden") == true);
  // The place frees: the page takes it without a click.
  bot.reset();
  const std::string teaching =
      "!document.getElementById('console-actions').hidden && "
      "document.getElementById('status').textContent.startsWith('teacher of')";
  CHECK(browser.waitFor(teaching, 15));
  // Reloaded, it is the teacher again at once (the old page's socket closes as it goes;
  // once a reload met ERROR_NO_SLOT for some 6 s).
  const auto reloaded = std::chrono::steady_clock::now();
  browser.navigate("http://127.0.0.1:" + std::to_string(port) + "/?token=page-secret");
  CHECK(browser.waitFor(teaching + " && document.getElementById('console-log').textContent"
                                   ".indexOf('ERROR_NO_SLOT') < 0",
                        10));
  CHECK(std::chrono::steady_clock::now() - reloaded < 3s);
  std::remove(token.c_str());
}

TEST_CASE("a page that joins late shows the teacher's counts, not what it saw",
          "[viewer][browser][integration]") {
  ServerProcess server({"--http", "0"});
  test::HeadlessBrowser browser;
  Client teacher;
  teacher.connect("127.0.0.1", server.port());
  teacher.hello(wire::ROLE_TEACHER, "teacher-bot");
  // What teacher-bot publishes after its fifth episode.
  wire::Mind mind;
  mind.set_summary("stage 2 of 2 (fetch), episode 5: 4 of the last 5 met; criterion 9 of 10");
  (*mind.mutable_counters())["episode"] = 5;
  (*mind.mutable_counters())["rewards"] = 7;
  publish(teacher, mind);
  std::this_thread::sleep_for(300ms);
  browser.open("http://127.0.0.1:" + std::to_string(server.httpPort()) + "/", 1000, 600);
  REQUIRE(browser.waitFor("window.viewerStats.percepts >= 3", 30));
  CHECK(browser.waitFor("document.getElementById('episode').textContent === '5'", 5));
  CHECK(browser.evaluate("document.getElementById('teacher-counters').textContent") ==
        "stage 2 of 2 (fetch), episode 5: 4 of the last 5 met; criterion 9 of 10");
  // A reward given since is counted on top of the teacher's.
  wire::Command reward;
  reward.mutable_reward()->set_agent("dog");
  reward.mutable_reward()->set_value(1);
  REQUIRE(teacher.awaitReply(teacher.send(reward)).accepted());
  CHECK(browser.waitFor("document.getElementById('rewards').textContent === '8'", 5));
}

TEST_CASE("the page names what it draws, the agent in a colour of its own, the held thing lit",
          "[viewer][browser][integration]") {
  ServerProcess server({"--http", "0"});
  test::HeadlessBrowser browser;
  browser.open("http://127.0.0.1:" + std::to_string(server.httpPort()) + "/", 1000, 600);
  REQUIRE(
      browser.waitFor("window.viewerStats.percepts >= 3 && objects.has('ball') && "
                      "avatars.has('dog')",
                      30));
  // Every object and avatar has its name above it.
  CHECK(browser.evaluate(
            "[...objects.keys()].every(n => objects.get(n).label.userData.label === n)") == true);
  CHECK(browser.evaluate(
            "avatars.get('dog').children.some(c => c.userData.label === 'dog (agent)')") == true);
  // The agent's body is far in colour from every object's.
  CHECK(browser.evaluate(
            "(() => { const a = avatars.get('dog').children[0].material.color;"
            " return [...objects.values()].every(o => {"
            "   const c = o.mesh.material.color;"
            "   return Math.hypot(a.r - c.r, a.g - c.g, a.b - c.b) > 0.35; }); })()") == true);
  // What is held glows, and stops when put down.
  CHECK(browser.evaluate("(() => { const b = objects.get('ball');"
                         " updateObjects([{id: 'ball', held: true, position: b.position}]);"
                         " const lit = b.mesh.material.emissive.getHex() !== 0;"
                         " updateObjects([{id: 'ball', held: false, position: b.position}]);"
                         " return lit && b.mesh.material.emissive.getHex() === 0; })()") == true);
  // Following, the camera is behind the agent, looking along its heading.
  CHECK(browser.evaluate("(() => { follow.checked = true; const dog = avatars.get('dog');"
                         " dog.rotation.z = 1.2; updateFollow();"
                         " const d = controls.target.clone().sub(camera.position);"
                         " return Math.abs(Math.atan2(d.y, d.x) - 1.2) < 0.01; })()") == true);
}

TEST_CASE("the proof tree folds by its premises and keeps its indentation",
          "[viewer][browser][integration]") {
  ServerProcess server({"--http", "0"});
  test::HeadlessBrowser browser;
  Client agent;
  agent.connect("127.0.0.1", server.port());
  agent.hello(wire::ROLE_AGENT, "agent");
  wire::Mind mind;
  mind.set_summary("following a plan to Reward");
  mind.set_proof(
      "Reward <0.55, 0.012> [1] by ModusPonensRule from\n"
      "  PredImp(holding ball-1, Reward) <0.89, 0.012> (axiom)\n"
      "  holding ball-1 <0.50, 0.02> [2] by ModusPonensRule from\n"
      "    PredImp(try lift ball-1, holding ball-1) <0.61, 0.025> (axiom)\n"
      "    try lift ball-1 <1.00, 1> (axiom)\n");
  publish(agent, mind);
  browser.open("http://127.0.0.1:" + std::to_string(server.httpPort()) + "/", 1000, 600);
  REQUIRE(browser.waitFor("document.querySelectorAll('#proof details').length === 2", 30));
  // Two lines with premises fold; the three axioms are leaves, indented as sent.
  CHECK(browser.evaluate("document.querySelectorAll('#proof div').length") == 3);
  CHECK(browser.evaluate("document.querySelector('#proof details details summary').textContent") ==
        "  holding ball-1 <0.50, 0.02> [2] by ModusPonensRule from");
  CHECK(browser.evaluate("(() => { const top = document.querySelector('#proof details');"
                         " top.querySelector('summary').click(); return top.open; })()") == false);
}
