// What the writers write reads back with VTK's own readers; a .pvd left by an interrupted run lists
// exactly the finished frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "geometry/seeding.hpp"
#include "io/vtk_writers.hpp"

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;

ParticleSet<2> small_tank() {
  geometry::SeedingInput<2> in;
  in.r0 = 0.1;
  in.density = 1000;
  in.layers = 2;
  geometry::BoxWall<2> wall;
  wall.name = "tank";
  wall.lower << 0, 0;
  wall.upper << 1, 1;
  wall.closed = {true, true, true, false};
  in.walls.push_back(wall);
  in.fluid.push_back({Vec<2>(0, 0), Vec<2>(0.5, 0.5), Vec<2>(0.3, -0.2)});
  return geometry::seed_particles(in);
}

std::vector<std::string> pvd_files(const fs::path& pvd) {
  std::ifstream in(pvd);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("</VTKFile>"), std::string::npos) << "truncated .pvd";
  std::vector<std::string> files;
  const std::regex entry("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  return files;
}

TEST(VtkWriters, ParticlesReadBackWithArrays) {
  const fs::path dir = fs::temp_directory_path() / "fibresph_vtk_test";
  fs::remove_all(dir);
  const auto particles = small_tank();
  ParticleSeries series(dir, "particles");
  series.add(make_particle_frame(particles, 0.0, 0));
  series.add(make_particle_frame(particles, 0.5, 10));

  const auto files = pvd_files(series.pvd_path());
  ASSERT_EQ(files.size(), 2u);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / files[1]).c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfPoints(), particles.size());
  EXPECT_EQ(grid->GetNumberOfCells(), particles.size());
  for (const char* name : {"velocity", "pressure", "shear_rate", "effective_viscosity", "kind", "free_surface"})
    ASSERT_NE(grid->GetPointData()->GetArray(name), nullptr) << name;
  auto* velocity = grid->GetPointData()->GetArray("velocity");
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);  // 3 components in 2D too
  EXPECT_DOUBLE_EQ(velocity->GetComponent(0, 0), 0.3);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(0, 1), -0.2);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(0, 2), 0.0);
  auto* kind = grid->GetPointData()->GetArray("kind");
  int fluid = 0, wall = 0, dummy = 0;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    const int k = static_cast<int>(kind->GetComponent(i, 0));
    fluid += k == 0;
    wall += k == 1;
    dummy += k == 2;
  }
  EXPECT_EQ(fluid, particles.fluid_count);
  EXPECT_GT(wall, 0);
  EXPECT_GT(dummy, 0);
  fs::remove_all(dir);
}

TEST(VtkWriters, InterruptedRunLeavesAValidCollection) {
  const fs::path dir = fs::temp_directory_path() / "fibresph_vtk_interrupted";
  fs::remove_all(dir);
  const auto particles = small_tank();
  {
    ParticleSeries series(dir, "particles");
    for (int i = 0; i < 3; ++i) series.add(make_particle_frame(particles, 0.1 * i, i));
  }
  // A run killed while writing frame 4 leaves only a temporary file behind.
  std::ofstream(dir / "particles" / ".particles_000003.vtu.tmp123") << "<VTKFile half";
  const auto files = pvd_files(dir / "particles.pvd");
  ASSERT_EQ(files.size(), 3u);
  for (const auto& f : files) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir / f).c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), particles.size()) << f;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fibresph::io
