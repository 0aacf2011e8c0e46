#pragma once
// Pictures for Python: frames drawn by the renderer into NumPy images
// (uint8, (height, width, 3), rows from the top), PNG files, comparisons
// and movies (images.cpp).

#include <vector>

#include "bindings.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/renderer.hpp"

namespace granmovie::python {

// Draws a frame as granmovie's commands do (the GIL released meanwhile).
py::array render_image(const Frame& frame, const render::RenderStyle& style, render::FrameHistory* history);
// An image as NumPy RGB, and back (RGB or RGBA, uint8).
py::array image_array(const render::Image& image);
render::Image image_of(const py::array& array);
// What `granmovie render --set` allows: the look only (render.*,
// species.NAME.color, title, output.layout); ValueError otherwise.
void check_look_overrides(const std::vector<std::string>& overrides);

}  // namespace granmovie::python
