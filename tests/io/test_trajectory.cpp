// Trajectory files against the formats' own rules (docs/export.md), on a
// hand-made frame: the GSD file layer's header, name list and sorted index,
// read back byte by byte; the extended XYZ text line by line. Readers of other
// programs check the same files end to end (tests/cli/export_cli.sh).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "granmovie/io/trajectory_writer.hpp"
#include "temp_dir.hpp"

using namespace granmovie;

namespace {

Frame two_disks(double time) {
  Frame f;
  f.time = time;
  f.box = {0.02, 0.01};
  f.position = {{0.001, 0.002}, {0.019, 0.0095}};
  f.velocity = {{0.5, -0.25}, {0, 1}};
  f.species = {1, 0};
  f.species_radius = {2.5e-4, 5e-4};
  return f;
}

const io::TrajectorySpecies species{{"small", "large"}, {1, 8}};

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class T>
T at(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

TEST(Trajectory, FormatFromNameOrExtension) {
  EXPECT_EQ(io::trajectory_format_of("a/b.gsd"), io::TrajectoryFormat::Gsd);
  EXPECT_EQ(io::trajectory_format_of("b.XYZ"), io::TrajectoryFormat::Xyz);
  EXPECT_FALSE(io::trajectory_format_of("b.txt"));
  EXPECT_FALSE(io::trajectory_format_of("gsd"));
  EXPECT_EQ(io::parse_trajectory_format("GSD"), io::TrajectoryFormat::Gsd);
  EXPECT_FALSE(io::parse_trajectory_format("pdb"));
}

TEST(Trajectory, GsdLayout) {
  const test::TempDir dir("trajectory");
  const auto path = dir / "t.gsd";
  auto writer = io::open_trajectory(path, io::TrajectoryFormat::Gsd, species);
  writer->add(two_disks(0.5), 3);
  writer->add(two_disks(0.75), 4);
  writer->finish();
  const std::string b = read_all(path);

  ASSERT_GE(b.size(), 256u);
  EXPECT_EQ(at<std::uint64_t>(b, 0), 0x65DF65DF65DF65DFULL);                // magic
  EXPECT_EQ(at<std::uint32_t>(b, 40), 1u << 16 | 4);                         // hoomd schema 1.4
  EXPECT_EQ(at<std::uint32_t>(b, 44), 2u << 16);                             // file layer 2.0
  EXPECT_STREQ(b.data() + 112, "hoomd");
  EXPECT_EQ(std::string(b.data() + 48, 10), "granmovie ");
  const auto index_at = at<std::uint64_t>(b, 8), entries = at<std::uint64_t>(b, 16);
  const auto names_at = at<std::uint64_t>(b, 24), name_blocks = at<std::uint64_t>(b, 32);
  EXPECT_EQ(index_at + entries * 32, b.size());  // the index ends the file
  ASSERT_LE(names_at + name_blocks * 64, index_at);

  // The names: NUL-separated, padded to a multiple of 64 bytes, ending in a NUL.
  std::vector<std::string> names;
  for (std::size_t p = names_at; p < names_at + name_blocks * 64 && b[p]; p += names.back().size() + 1)
    names.emplace_back(b.data() + p);
  EXPECT_EQ(b[names_at + name_blocks * 64 - 1], '\0');
  const std::vector<std::string> expected{"configuration/step", "configuration/dimensions", "configuration/box",
                                          "particles/N",        "particles/types",          "particles/typeid",
                                          "particles/mass",     "particles/diameter",       "particles/position",
                                          "particles/velocity", "log/time"};
  EXPECT_EQ(names, expected);

  // The index: 11 chunks per frame, sorted by (frame, name id), each inside the data.
  ASSERT_EQ(entries, 22u);
  for (std::size_t e = 0; e < entries; ++e) {
    const std::size_t p = index_at + 32 * e;
    const auto frame = at<std::uint64_t>(b, p), n = at<std::uint64_t>(b, p + 8);
    const auto location = at<std::int64_t>(b, p + 16);
    const auto m = at<std::uint32_t>(b, p + 24);
    const auto id = at<std::uint16_t>(b, p + 28);
    EXPECT_EQ(frame, e / 11);
    EXPECT_EQ(id, e % 11);
    EXPECT_EQ(b[p + 31], 0);  // flags
    EXPECT_GE(location, 256);
    EXPECT_LE(static_cast<std::uint64_t>(location) + n * m, names_at);
  }
  // Spot values of frame 1: step, box (mm), positions shifted to the centred box (mm), time.
  const auto chunk = [&](std::size_t frame, std::size_t id) {
    return static_cast<std::size_t>(at<std::int64_t>(b, index_at + 32 * (frame * 11 + id) + 16));
  };
  EXPECT_EQ(at<std::uint64_t>(b, chunk(1, 0)), 4u);
  EXPECT_EQ(at<std::uint8_t>(b, chunk(1, 1)), 2);
  EXPECT_EQ(at<float>(b, chunk(1, 2)), 20.0f);
  EXPECT_EQ(at<float>(b, chunk(1, 2) + 4), 10.0f);
  EXPECT_EQ(at<float>(b, chunk(1, 2) + 8), 0.0f);
  EXPECT_EQ(at<std::uint32_t>(b, chunk(1, 5)), 1u);          // typeid of disk 0
  EXPECT_EQ(at<float>(b, chunk(1, 6)), 8.0f);                 // its mass
  EXPECT_EQ(at<float>(b, chunk(1, 7)), 1.0f);                 // its diameter, mm
  EXPECT_FLOAT_EQ(at<float>(b, chunk(1, 8)), -9.0f);          // x: 1 mm - 10 mm
  EXPECT_FLOAT_EQ(at<float>(b, chunk(1, 8) + 4), -3.0f);      // y: 2 mm - 5 mm
  EXPECT_FLOAT_EQ(at<float>(b, chunk(1, 8) + 12 + 4), 4.5f);  // disk 1's y: 9.5 mm - 5 mm
  EXPECT_FLOAT_EQ(at<float>(b, chunk(1, 9)), 500.0f);         // vx, mm/s
  EXPECT_EQ(at<double>(b, chunk(1, 10)), 0.75);
  EXPECT_EQ(std::string(b.data() + chunk(1, 4), 12), std::string("small\0large\0", 12));  // types, 6 wide
}

TEST(Trajectory, GsdRefusesBadFrames) {
  const test::TempDir dir("trajectory");
  auto writer = io::open_trajectory(dir / "t.gsd", io::TrajectoryFormat::Gsd, species);
  EXPECT_THROW(writer->finish(), io::IoError);  // no frame
  Frame f = two_disks(0);
  writer->add(f, 0);
  f.position.push_back({0, 0});
  f.species.push_back(0);
  f.velocity.push_back({0, 0});
  EXPECT_THROW(writer->add(f, 1), io::IoError);  // another number of particles
  f = two_disks(0);
  f.species[0] = 5;
  EXPECT_THROW(writer->add(f, 1), io::IoError);  // no such species
  EXPECT_THROW(io::open_trajectory(dir.path(), io::TrajectoryFormat::Gsd, species), io::IoError);
}

TEST(Trajectory, XyzText) {
  const test::TempDir dir("trajectory");
  const auto path = dir / "t.xyz";
  auto writer = io::open_trajectory(path, io::TrajectoryFormat::Xyz, {{"small one", ""}, {1, 8}});
  writer->add(two_disks(0.1), 7);
  Frame still = two_disks(0.2);
  still.velocity.clear();
  writer->add(still, 8);
  writer->finish();
  EXPECT_EQ(read_all(path),
            "2\n"
            "Lattice=\"20 0 0 0 10 0 0 0 1\" Origin=\"0 0 -0.5\" pbc=\"T T F\" "
            "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1 Time=0.1 Step=7\n"
            "species1 1 2 0 500 -250 0 0.5 8\n"
            "small_one 19 9.5 0 0 1000 0 0.25 1\n"
            "2\n"
            "Lattice=\"20 0 0 0 10 0 0 0 1\" Origin=\"0 0 -0.5\" pbc=\"T T F\" "
            "Properties=species:S:1:pos:R:3:radius:R:1:mass:R:1 Time=0.2 Step=8\n"
            "species1 1 2 0 0.5 8\n"
            "small_one 19 9.5 0 0.25 1\n");
}

TEST(Trajectory, XyzWallsAreNotPeriodicAndCarryTheirSurfaces) {
  const test::TempDir dir("trajectory-walls");
  const auto path = dir / "w.xyz";
  auto writer = io::open_trajectory(path, io::TrajectoryFormat::Xyz, species);
  Frame f = two_disks(0.1);
  // A floor 0.25 mm up (vibrating), a thermal ceiling; x periodic.
  f.walls = {{true, 2.5e-4, false, true}, {true, 0, true, false}, {}, {}};
  writer->add(f, 0);
  f.walls = {{true, 2.5e-4}, {true, 0}, {true, 1e-4}, {true, 0}};
  writer->add(f, 1);
  writer->finish();
  const std::string text = read_all(path);
  EXPECT_NE(text.find("pbc=\"T F F\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1 Time=0.1 Step=0 "
                      "wall_bottom=0.25 wall_top=0 wall_top_thermal=T\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("pbc=\"F F F\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:mass:R:1 Time=0.1 Step=1 "
                      "wall_bottom=0.25 wall_top=0 wall_left=0.1 wall_right=0\n"),
            std::string::npos) << text;
}
