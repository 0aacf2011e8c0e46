// fuzz_scene: scene text and --set overrides through scene::parse_scene.
//
// The input is TOML text, optionally followed by a line "#--set" and then one
// override per line (at most 8), as `granmovie run SCENE --set A --set B`
// passes them. SceneError is the documented answer to bad input. A finding is
// anything else: another exception, a crash, a sanitizer report, a leak, a
// hang; or a scene that parses but whose stored text (SceneFile::text, what a
// run file keeps and RunReader parses back) does not parse again to the same
// stored text.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_input.hpp"
#include "granmovie/scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace granmovie;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view text = input;
  std::vector<std::string> overrides;
  constexpr std::string_view separator = "\n#--set\n";
  if (const auto at = input.find(separator); at != std::string_view::npos) {
    text = input.substr(0, at + 1);
    std::string_view rest = input.substr(at + separator.size());
    while (!rest.empty() && overrides.size() < 8) {
      const auto end = rest.find('\n');
      overrides.emplace_back(rest.substr(0, end));
      if (end == std::string_view::npos) break;
      rest.remove_prefix(end + 1);
    }
  }
  scene::SceneFile file;
  try {
    file = scene::parse_scene(text, "fuzz.toml", overrides);
  } catch (const scene::SceneError&) {
    return 0;
  }
  try {
    const scene::SceneFile again = scene::parse_scene(file.text, "fuzz.toml (stored)");
    if (again.text != file.text) fuzz::finding("the stored scene text does not parse back to itself");
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fuzz::finding("the stored scene text of a valid scene is refused");
  }
  return 0;
}
