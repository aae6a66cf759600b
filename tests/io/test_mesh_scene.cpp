// Scenes with 3D walls of the user's own shape (key meshes): the file is found from the scene's
// folder, the walls come after the others with their own conditions, and a mesh that cannot be a
// wall is refused naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace fibresph::io {
namespace {

const std::string scene_file = std::string(FIBRESPH_SOURCE_DIR) + "/examples/mesh_mould_3d.json";

TEST(MeshScene, FilesAreFoundFromTheSceneFolderAndBecomeWalls) {
  // Coarse, so that seeding is quick; the duct former slips.
  const Scene s = load_scene(scene_file, {"resolution.r0=0.02", "meshes.1.condition=free_slip"});
  const auto setup = make_setup<3>(s);
  ASSERT_EQ(setup.seeding.meshes.size(), 2u);
  EXPECT_TRUE(std::filesystem::path(setup.seeding.meshes[0].file).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(setup.seeding.meshes[1].file));
  ASSERT_EQ(setup.settings.walls.size(), 2u);
  EXPECT_EQ(setup.settings.walls[1].name, "duct_former");
  EXPECT_EQ(setup.settings.walls[1].condition, WallCondition::free_slip);
  const auto particles = geometry::seed_particles(setup.seeding);
  std::vector<int> per_wall(2, 0);
  for (int k = 0; k < particles.boundary_count(); ++k) ++per_wall.at(particles.wall_index[k]);
  EXPECT_GT(per_wall[0], 0);
  EXPECT_GT(per_wall[1], 0);
}

TEST(MeshScene, BadMeshesAreRefusedNamingTheKey) {
  const std::string open_box = std::string(FIBRESPH_SOURCE_DIR) + "/tests/data/open_box.off";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"meshes.0.file=missing.stl"}, "key 'meshes.0.file'"},
      {{"meshes.0.file=" + open_box}, "is not closed"},
      {{"meshes.1.translate=[0.3,0,0]"}, "key 'meshes.1'"},
      {{"meshes.0.scale=-1"}, "key 'meshes.0.scale'"},
      {{"meshes.0.colour=red"}, "key 'meshes.0.colour'"},
      {{"meshes.0.condition=navier_slip"}, "key 'meshes.0.slip_length'"}};
  for (const auto& [overrides, expected] : cases) {
    try {
      load_scene(scene_file, overrides);
      ADD_FAILURE() << "accepted " << overrides[0];
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("mesh_mould_3d.json"), std::string::npos) << e.what();
    }
  }
}

TEST(MeshScene, MeshesAreThreeDimensional) {
  try {
    load_scene(std::string(FIBRESPH_SOURCE_DIR) + "/examples/dam_break_2d.json", {"meshes=[{\"file\":\"a.stl\"}]"});
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'meshes.0'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fibresph::io
