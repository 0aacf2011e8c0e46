#pragma once
// Where granmovie's data files (share/granmovie/: the font, the profile plot
// script, the scenes) are found at run time. No path is compiled in: they are
// looked up relative to the running program and to this library, which is the
// same in an installed tree (bin/, lib/, share/granmovie/) and in the build
// tree (which has that layout), so an installed tree can be moved anywhere and
// needs neither the source tree nor the build tree.

#include <filesystem>
#include <optional>
#include <vector>

namespace granmovie::render {

// The folders searched, in order:
//  1. $GRANMOVIE_ASSETS, when set (an override; the source tree's assets/ works);
//  2. the program's folder/../share/granmovie (from /proc/self/exe): the
//     installed program, or the program in the build tree;
//  3. this library's folder/../share/granmovie: a program built against an
//     installed granmovie (examples/image-regression).
std::vector<std::filesystem::path> data_dirs();

// The first existing file `relative` (e.g. "fonts/DejaVuSans.ttf") in those
// folders, or nothing.
std::optional<std::filesystem::path> find_data_file(const std::filesystem::path& relative);

// find_data_file, or a RenderError naming the file and every folder searched.
std::filesystem::path data_file(const std::filesystem::path& relative);

}  // namespace granmovie::render
