// scripts/plot-learning, run as a user runs it: the PNG it makes has the
// runs' curves in their colours, and the table it plotted is the logs'.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "ChildProcess.h"
#include "PngImage.h"
#include "TestPaths.h"

using namespace fetchworld;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run(const std::vector<std::string>& argv) {
  test::ChildProcess p(argv);
  for (int i = 0; i < 3000 && p.running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return p.stop();
}

// Pixels close to a colour, anywhere in the image.
int pixelsOf(const test::PngImage& image, int r, int g, int b) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const test::Rgb p = image.at(x, y);
      n += std::abs(p.r - r) < 12 && std::abs(p.g - g) < 12 && std::abs(p.b - b) < 12;
    }
  }
  return n;
}
}  // namespace

TEST_CASE("plot-learning draws every run's curves and writes the table it plotted", "[plot]") {
  const std::string dir = "/tmp/fetchworld-plot-test-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  // Run a: fails its first four episodes of stage 2, then succeeds; run b always succeeds.
  {
    std::ofstream a(dir + "/a.jsonl"), b(dir + "/b.jsonl");
    for (int e = 1; e <= 12; ++e) {
      const std::string stage = e <= 2 ? "stage 1" : "stage 2";
      const bool success = e <= 2 || e > 6;
      a << "{\"episode\":" << e << ",\"stage\":\"" << stage << "\",\"success\":"
        << (success ? "true" : "false")
        // As teacher-bot writes them: a failure has no time to return, and lasted the timeout.
        << ",\"sim_time_to_return\":"
        << (success ? std::to_string(10 + e) : std::string("null,\"sim_seconds\":60")) << "}\n";
      b << "{\"episode\":" << e << ",\"stage\":\"" << stage
        << "\",\"success\":true,\"sim_time_to_return\":" << 20 << "}\n";
    }
  }
  const std::string png = dir + "/curves.png", table = dir + "/curves.tsv";
  REQUIRE(run({FETCHWORLD_SOURCE_DIR "/scripts/plot-learning", dir + "/a.jsonl", dir + "/b.jsonl",
               "--label", "learner a", "--label", "learner b", "--criterion", "3/4", "-o", png,
               "--data", table}) == 0);
  const test::PngImage image(slurp(png));
  CHECK(image.width() == 1000);
  CHECK(image.height() == 700);
  CHECK(pixelsOf(image, 0x1f, 0x77, 0xb4) > 200);  // run a's colour
  CHECK(pixelsOf(image, 0xd6, 0x27, 0x28) > 200);  // run b's
  const std::string rows = slurp(table);
  // Run a's rate over the last 4 after episode 6 (four failures): 0; after 10: 1.
  CHECK_THAT(rows, Catch::Contains("learner a\t6\tstage 2\t0\t0.0000\t60.000"));
  CHECK_THAT(rows, Catch::Contains("learner a\t8\tstage 2\t1\t0.5000\t18.000"));
  CHECK_THAT(rows, Catch::Contains("learner a\t10\tstage 2\t1\t1.0000\t20.000"));
  CHECK_THAT(rows, Catch::Contains("learner b\t12\tstage 2\t1\t1.0000\t20.000"));

  std::ofstream(dir + "/bad.jsonl") << "{\"episode\": 1}\n";
  CHECK(run({FETCHWORLD_SOURCE_DIR "/scripts/plot-learning", dir + "/bad.jsonl", "-o", png}) == 2);
  std::filesystem::remove_all(dir);
}
