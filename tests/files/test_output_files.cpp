// granmovie::files: who a file is (device and inode, whatever its spelling),
// which outputs a command may write, and new files made at temporary names
// without following or truncating what is there.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "granmovie/files/output_files.hpp"
#include "temp_dir.hpp"

namespace granmovie::files {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The message of check(), or "" when it passes.
std::string refusal(const CommandFiles& files) {
  try {
    files.check();
  } catch (const FileError& e) {
    return e.what();
  }
  return {};
}

TEST(OutputFiles, OneFileWhateverItsSpelling) {
  test::TempDir dir("files-identity");
  write_text(dir / "R.h5", "run");
  fs::create_directory(dir / "x");
  fs::create_symlink("R.h5", dir / "link.h5");
  fs::create_hard_link(dir / "R.h5", dir / "hard.h5");
  const auto run = identity_of(dir / "R.h5");
  ASSERT_TRUE(run);
  EXPECT_TRUE(run->new_name.empty());
  for (const char* spelled : {"x/../R.h5", "./R.h5", "link.h5", "hard.h5"}) EXPECT_EQ(identity_of(dir / spelled), run) << spelled;
  // Names not made yet: their nearest folder and the rest of the name.
  EXPECT_EQ(identity_of(dir / "new.png"), identity_of(dir / "x/../new.png"));
  EXPECT_EQ(identity_of(dir / "a/b/new.png"), identity_of(dir / "a/b/./new.png"));
  EXPECT_NE(identity_of(dir / "a/b/new.png"), identity_of(dir / "a/c/new.png"));
  EXPECT_NE(identity_of(dir / "new.png"), run);
  // A link to a name not made yet is that name.
  fs::create_symlink("made-later.png", dir / "dangling.png");
  EXPECT_EQ(identity_of(dir / "dangling.png"), identity_of(dir / "made-later.png"));
}

TEST(OutputFiles, AnOutputThatIsAnInputIsRefusedNamingBoth) {
  test::TempDir dir("files-clash");
  write_text(dir / "R.h5", "run");
  fs::create_symlink(dir / "R.h5", dir / "L.png");
  fs::create_hard_link(dir / "R.h5", dir / "H.png");
  for (const char* out : {"L.png", "H.png", "R.h5"}) {
    CommandFiles files;
    files.input("the run file", dir / "R.h5");
    files.output("-o", dir / out);
    const std::string message = refusal(files);
    EXPECT_NE(message.find("-o " + (dir / out).string() + " is the same file as the run file " + (dir / "R.h5").string()),
              std::string::npos)
        << message;
  }
  CommandFiles two;
  two.output("output.hdf5", dir / "new/run.h5");
  two.output("output.snapshot", dir / "new/./run.h5");
  EXPECT_NE(refusal(two).find("output.hdf5 " + (dir / "new/run.h5").string() + " and output.snapshot"), std::string::npos);
  CommandFiles fine;
  fine.input("the run file", dir / "R.h5");
  fine.output("-o", dir / "other.png");
  fine.output("--csv", dir / "other.csv");
  EXPECT_EQ(refusal(fine), "");
  EXPECT_EQ(read_text(dir / "R.h5"), "run");
}

TEST(OutputFiles, OnlyRegularFilesAreOutputs) {
  test::TempDir dir("files-special");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0644), 0);
  fs::create_directory(dir / "folder");
  fs::create_symlink(dir / "fifo", dir / "to-fifo");
  for (const auto& [name, kind] : {std::pair{(dir / "fifo").string(), "a FIFO"}, std::pair{(dir / "to-fifo").string(), "a FIFO"},
                                   std::pair{std::string("/dev/null"), "a character device"}}) {
    CommandFiles files;
    files.output("-o", name);
    EXPECT_NE(refusal(files).find("-o " + name + ": not a regular file (" + kind + ")"), std::string::npos) << refusal(files);
  }
  CommandFiles folder;
  folder.output("-o", dir / "folder");
  EXPECT_NE(refusal(folder).find("is a folder"), std::string::npos);
  EXPECT_THROW(output_target(dir / "folder/"), FileError);
  // Links are followed to the file they name, the last of them perhaps not made yet.
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("c.png", dir / "b");
  EXPECT_EQ(output_target(dir / "a"), dir / "c.png");
  fs::create_symlink("loop", dir / "loop");
  EXPECT_THROW(output_target(dir / "loop"), FileError);
}

TEST(OutputFiles, NewFilesNeverFollowOrTruncateWhatIsThere) {
  test::TempDir dir("files-new");
  write_text(dir / "victim", "keep");
  fs::create_hard_link(dir / "victim", dir / "hard.partial");
  fs::create_symlink(dir / "victim", dir / "link.partial");
  for (const char* name : {"link.partial", "hard.partial", "fresh.partial"}) {
    UniqueFd fd = create_new_file(dir / name);
    ASSERT_TRUE(fd) << name;
    ASSERT_EQ(write(fd.get(), "new", 3), 3);
    EXPECT_EQ(fd.close(), 0);
    EXPECT_FALSE(fs::is_symlink(dir / name)) << name;
    EXPECT_EQ(read_text(dir / name), "new") << name;
  }
  EXPECT_EQ(read_text(dir / "victim"), "keep");
  // A folder or FIFO at a temporary name is refused, never removed.
  fs::create_directory(dir / "folder.partial");
  ASSERT_EQ(mkfifo((dir / "fifo.partial").c_str(), 0644), 0);
  EXPECT_THROW(create_new_file(dir / "folder.partial"), FileError);
  EXPECT_THROW(create_new_file(dir / "fifo.partial"), FileError);
  EXPECT_TRUE(fs::is_directory(dir / "folder.partial"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo.partial"));
  // Renamed into place; through a link, the file it names is replaced, the link kept.
  fs::create_symlink("target.png", dir / "out.png");
  write_text(dir / "target.png", "old");
  move_into_place(dir / "fresh.partial", output_target(dir / "out.png"), true);
  EXPECT_TRUE(fs::is_symlink(dir / "out.png"));
  EXPECT_EQ(read_text(dir / "target.png"), "new");
  EXPECT_FALSE(fs::exists(dir / "fresh.partial"));
  EXPECT_EQ(partial_name("dir/clip.mp4"), fs::path("dir/clip.partial.mp4"));
}

TEST(OutputFiles, TemporaryNamesAreTheirOwn) {
  test::TempDir dir("files-temporary");
  write_text(dir / "victim", "keep");
  write_text(dir / "scene.toml", "scene");
  fs::create_symlink(dir / "victim", dir / "run.h5.partial");
  fs::create_symlink(dir / "victim", dir / "run.h5.checkpoint.new");
  CommandFiles links;  // two links to one file at two temporary names: two names
  links.input("the scene", dir / "scene.toml");
  links.temporary("the partial file", dir / "run.h5.partial");
  links.temporary("the new checkpoint", dir / "run.h5.checkpoint.new");
  EXPECT_EQ(refusal(links), "");
  CommandFiles clash;
  clash.output("output.snapshot", dir / "run.h5.partial");
  clash.temporary("the partial file", dir / "run.h5.partial");
  EXPECT_NE(refusal(clash).find("name the same file"), std::string::npos);
  CommandFiles scene;  // the scene itself at a temporary name would be removed
  scene.input("the scene", dir / "scene.toml");
  scene.temporary("the partial file", dir / "./scene.toml");
  EXPECT_NE(refusal(scene).find("is the same file as the scene"), std::string::npos);
}

}  // namespace
}  // namespace granmovie::files
