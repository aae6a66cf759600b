// Pictures and the report of a run folder, the shared coarse casting with fibres
// (support/casting_run.hpp): the images have the requested size and are not blank, the colour under
// known particles is the colour map's, a run with no DISPLAY still renders (private Xvfb), and the
// report references only files that exist and quotes the numbers of the CSV files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "io/run_folder.hpp"
#include "io/vtk_writers.hpp"
#include "postproc/private_x_server.hpp"
#include "postproc/render.hpp"
#include "postproc/run_description.hpp"
#include "support/casting_run.hpp"

namespace fibresph::postproc {
namespace {

namespace fs = std::filesystem;

using testing::shell;

std::string binary() { return FIBRESPH_BINARY; }

class RunFolder : public ::testing::Test {
 protected:
  // ctest runs each test in its own process, side by side: one folder per process.
  static fs::path dir() { return fs::temp_directory_path() / ("fibresph_test_render_run_" + std::to_string(::getpid())); }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
  // A copy: the tests write their pictures and the report into it.
  static void SetUpTestSuite() { testing::copy_of_casting_run(dir()); }
};

struct Picture {
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> pixels;  // row by row from the bottom
};

Picture read_png(const fs::path& png) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  Picture p;
  int dims[3];
  image->GetDimensions(dims);
  p.width = dims[0];
  p.height = dims[1];
  const int components = image->GetNumberOfScalarComponents();
  const auto* data = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < p.width * p.height; ++i)
    p.pixels.push_back({data[components * i], data[components * i + 1], data[components * i + 2]});
  return p;
}

bool close_to(const std::array<int, 3>& pixel, const std::array<unsigned char, 3>& colour) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(pixel[k] - colour[k]) > 2) return false;
  return true;
}

TEST_F(RunFolder, RenderedImageHasTheRequestedSizeAndIsNotBlank) {
  const fs::path png = dir() / "test_velocity.png";
  ASSERT_EQ(shell(binary() + " render " + dir().string() + " --color-by pressure --size 640x400 --out " + png.string() +
                  " --quiet"),
            0);
  const auto picture = read_png(png);
  EXPECT_EQ(picture.width, 640);
  EXPECT_EQ(picture.height, 400);
  int drawn = 0;
  for (const auto& p : picture.pixels) drawn += (p[0] < 250 || p[1] < 250 || p[2] < 250);
  EXPECT_GT(drawn, picture.width * picture.height / 20);  // walls, mix, fibres, colour bar
}

TEST_F(RunFolder, RendersWithoutADisplay) {
  const fs::path png = dir() / "test_no_display.png";
  ASSERT_EQ(shell("env -u DISPLAY " + binary() + " render " + dir().string() + " --time 0.3 --size 320x240 --out " +
                  png.string() + " --quiet"),
            0);
  const auto picture = read_png(png);
  EXPECT_EQ(picture.width, 320);
  EXPECT_EQ(picture.height, 240);
}

// Exit status and what the command said on stderr.
std::pair<int, std::string> run_capturing(const std::string& arguments) {
  FILE* pipe = popen((binary() + " " + arguments + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

TEST_F(RunFolder, BadArgumentsAndFoldersAreRefusedByName) {
  struct Case {
    std::string arguments, expected;
  };
  const fs::path empty = dir() / "not_a_run";
  fs::create_directories(empty);
  const std::vector<Case> cases{
      {"render " + dir().string() + " --color-by temperature", "--color-by 'temperature'"},
      {"render " + dir().string() + " --size 12by3", "--size '12by3'"},
      {"render /nonexistent/run", "'/nonexistent/run': no such run folder"},
      {"postprocess /nonexistent/run", "'/nonexistent/run': no such run folder"},
      {"report " + empty.string(), "has no scene.json"},
  };
  for (const auto& c : cases) {
    const auto [status, output] = run_capturing(c.arguments);
    EXPECT_EQ(status, 2) << c.arguments;
    EXPECT_NE(output.find(c.expected), std::string::npos) << c.arguments << ": " << output;
  }
}

// A hand-made frame in a copy of the run: slow mix on the left (0.2 m/s), fast on the right
// (0.8 m/s), a wall row below; coloured over [0, 1], each side shows its own map colour.
TEST_F(RunFolder, ColourUnderAKnownParticleIsTheMapsColour) {
  const fs::path hand = fs::temp_directory_path() / ("fibresph_test_render_hand_" + std::to_string(::getpid()));
  fs::remove_all(hand);
  fs::create_directories(hand);
  fs::copy_file(dir() / "scene.json", hand / "scene.json");
  io::ParticleFrame frame;
  std::vector<double> velocity, kind;
  const auto add = [&](double x, double y, double vx, double vy, int k) {
    frame.positions.insert(frame.positions.end(), {x, y, 0.0});
    velocity.insert(velocity.end(), {vx, vy, 0.0});
    kind.push_back(k);
    ++frame.points;
  };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      add(0.01 * i, 0.01 * j, 0.2, 0.0, 0);
      add(0.20 + 0.01 * i, 0.01 * j, 0.0, 0.8, 0);
    }
  for (int i = 0; i < 26; ++i) add(0.01 * i, -0.02, 0.0, 0.0, 1);
  frame.arrays = {{"velocity", 3, velocity}, {"kind", 1, kind}};
  io::ParticleSeries series(hand, "particles");
  series.add(frame);

  PrivateXServer display;
  RenderOptions options;
  options.width = 500;
  options.height = 300;
  options.range_min = 0.0;
  options.range_max = 1.0;
  const auto run = open_run(hand);
  render_frame(run, 0, options, hand / "hand.png");
  const auto picture = read_png(hand / "hand.png");
  const auto slow = map_colour(0.2, 0.0, 1.0), fast = map_colour(0.8, 0.0, 1.0);
  ASSERT_NE(slow, fast);
  int slow_left = 0, slow_right = 0, fast_left = 0, fast_right = 0;
  for (int row = 0; row < picture.height; ++row)
    for (int column = 0; column < picture.width * 0.8; ++column) {  // left of the colour bar
      const auto& p = picture.pixels[row * picture.width + column];
      const bool left = column < picture.width * 0.4;
      (left ? slow_left : slow_right) += close_to(p, slow);
      (left ? fast_left : fast_right) += close_to(p, fast);
    }
  RecordProperty("slow_pixels_left", slow_left);
  RecordProperty("fast_pixels_right", fast_right);
  EXPECT_GT(slow_left, 500);  // 36 particles of about 10 x 10 pixels
  EXPECT_GT(fast_right, 500);
  EXPECT_EQ(fast_left, 0);
  EXPECT_EQ(slow_right, 0);
  fs::remove_all(hand);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(RunFolder, ReportReferencesExistingFilesAndQuotesTheCsvNumbers) {
  // Given as a relative path, from the folder above: the report once looked for its images under
  // the folder's name twice.
  ASSERT_EQ(shell("cd '" + dir().parent_path().string() + "' && " + binary() + " report " + dir().filename().string() +
                  " --quiet"),
            0);
  const std::string html = read_text(dir() / "report.html");
  ASSERT_FALSE(html.empty());
  // Attribute values scanned by hand: std::regex recurses per character and overflows the stack
  // on the inlined images' hundred kilobytes.
  const auto attributes = [&](const std::string& name) {
    std::vector<std::string> values;
    const std::string open = " " + name + "=\"";
    for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
      const std::size_t begin = at + open.size(), end = html.find('"', begin);
      values.push_back(html.substr(begin, end - begin));
    }
    return values;
  };
  int files = 0, inlined = 0;
  for (const char* name : {"src", "href"})
    for (const auto& target : attributes(name)) {
      if (target.rfind("data:image/png;base64,", 0) == 0) {
        ++inlined;
        continue;
      }
      ++files;
      EXPECT_TRUE(fs::exists(dir() / target)) << target;
    }
  EXPECT_GE(inlined, 5);  // snapshots and plots, inlined: the page reads offline
  EXPECT_GE(files, 4);

  std::map<std::string, double> quoted;
  const auto keys = attributes("data-key"), values = attributes("data-value");
  ASSERT_EQ(keys.size(), values.size());
  for (std::size_t i = 0; i < keys.size(); ++i) quoted[keys[i]] = std::stod(values[i]);
  const auto last = [&](const char* csv, const char* column) {
    const auto table = io::read_csv(dir() / csv);
    return table.values(column).back();
  };
  for (const char* key : {"near_wall_fibre_share", "near_wall_mix_share", "near_wall_area_share", "orientation_factor_x", "orientation_factor_y",
                          "fibres_in_moulds"}) {
    ASSERT_TRUE(quoted.count(key)) << key;
    EXPECT_DOUBLE_EQ(quoted[key], last("fibre_history.csv", key)) << key;
  }
  ASSERT_TRUE(quoted.count("mould_fill_fraction"));
  EXPECT_DOUBLE_EQ(quoted["mould_fill_fraction"], last("fill.csv", "mould_fill_fraction"));
  EXPECT_DOUBLE_EQ(quoted["steps"], last("metrics.csv", "step"));
  EXPECT_DOUBLE_EQ(quoted["wall_seconds"], last("metrics.csv", "wall_seconds"));
  const auto leaks = io::read_csv(dir() / "metrics.csv").values("leaked_particles");
  EXPECT_DOUBLE_EQ(quoted["leaked_particles"], *std::max_element(leaks.begin(), leaks.end()));
}

}  // namespace
}  // namespace fibresph::postproc
