// gm.render, gm.write_png, gm.read_png, gm.compare_images,
// gm.difference_image and gm.Movie (images.hpp).
//
// One renderer for the process, made on first use: it owns an OSMesa context
// and a helper thread, so it is made once rather than per call, and a lock
// lets one thread draw at a time (the GIL is released while it draws). It is
// left to the process's exit rather than destroyed by Python's finalisation,
// whose order against the renderer's own threads is not ours to choose.

#include "images.hpp"

#include <mutex>
#include <sstream>

#include "errors.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/scene/look_overrides.hpp"

namespace granmovie::python {
namespace {

std::mutex renderer_lock;

render::Renderer& shared_renderer() {
  static render::Renderer* renderer = new render::Renderer();  // see above: never destroyed
  return *renderer;
}

SceneHandle scene_for(const FrameValue& frame, const SceneHandle& scene) {
  SceneHandle s = scene ? scene : frame.scene;
  if (!s) throw py::value_error("this frame has no scene: give the scene whose look draws it (render(frame, scene))");
  return s;
}

struct Movie {
  SceneHandle scene;
  render::RenderStyle style;
  render::FrameHistory history;
  std::unique_ptr<render::MovieEncoder> encoder;
  render::Image image;
  std::filesystem::path path, written;
  long long count = 0;  // frames added

  Movie(const std::filesystem::path& p, SceneHandle s, std::optional<double> fps)
      : scene(std::move(s)), style(scene::movie_style(scene->file)), path(p) {
    auto options = scene->file.output.movie_options;
    if (fps) {
      if (!(*fps > 0 && *fps <= 1000)) throw py::value_error("fps: expected frames per second in (0, 1000]");
      options.fps = *fps;
    }
    const auto size = render::page_size(style);
    encoder = as_file_failure([&] { return std::make_unique<render::MovieEncoder>(p, size.width, size.height, options); });
  }
  render::MovieEncoder& open() {
    if (!encoder) throw std::runtime_error("the movie " + path.string() + " is closed");
    return *encoder;
  }
  void add_frame(const FrameValue& frame) {
    auto& e = open();
    const py::gil_scoped_release unlocked;
    const std::lock_guard lock(renderer_lock);
    shared_renderer().render(frame.frame, style, image, &history);
    as_file_failure([&] { e.add(image); });
    ++count;
  }
  void add_image(const py::array& a) {
    auto& e = open();
    const render::Image picture = image_of(a);
    const auto size = render::page_size(style);
    if (picture.width != size.width || picture.height != size.height)
      throw py::value_error("image of " + std::to_string(picture.width) + " x " + std::to_string(picture.height) +
                            " px: this movie's frames are " + std::to_string(size.width) + " x " +
                            std::to_string(size.height));
    const py::gil_scoped_release unlocked;
    as_file_failure([&] { e.add(picture); });
    ++count;
  }
  // complete: renamed to its name; otherwise kept under its ".partial" name.
  std::filesystem::path close(bool complete = true) {
    if (!encoder) return written;
    auto e = std::move(encoder);
    const py::gil_scoped_release unlocked;
    written = as_file_failure([&] { return complete ? e->finish() : e->finish_partial(); });
    return written;
  }
};

}  // namespace

void check_look_overrides(const std::vector<std::string>& overrides) {
  if (const auto problem = scene::look_override_problem(overrides, scene::LookUse::Render))
    throw py::value_error("set " + problem->override_text + ": " + problem->why +
                          (problem->not_a_look ? "; the physics is the frame's" : ""));
}

py::array image_array(const render::Image& image) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  for (std::size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  return owned(std::move(rgb), {image.height, image.width, 3});
}

render::Image image_of(const py::array& array) {
  if (array.dtype().kind() != 'u' || array.itemsize() != 1 || array.ndim() != 3 ||
      (array.shape(2) != 3 && array.shape(2) != 4))
    throw py::value_error("expected an image: a uint8 array (height, width, 3) or (height, width, 4)");
  const auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const auto h = a.shape(0), w = a.shape(1), c = a.shape(2);
  if (h <= 0 || w <= 0 || h > render::max_png_side || w > render::max_png_side)
    throw py::value_error("image of " + std::to_string(w) + " x " + std::to_string(h) + " px: expected 1 to " +
                          std::to_string(render::max_png_side) + " px a side");
  render::Image image(static_cast<int>(w), static_cast<int>(h));
  const std::uint8_t* in = a.data();
  for (py::ssize_t p = 0; p < h * w; ++p) {
    for (py::ssize_t k = 0; k < 3; ++k) image.rgba[static_cast<std::size_t>(p * 4 + k)] = in[p * c + k];
    image.rgba[static_cast<std::size_t>(p * 4 + 3)] = c == 4 ? in[p * c + 3] : 255;
  }
  return image;
}

py::array render_image(const Frame& frame, const render::RenderStyle& style, render::FrameHistory* history) {
  render::Image image;
  {
    const py::gil_scoped_release unlocked;
    const std::lock_guard lock(renderer_lock);
    shared_renderer().render(frame, style, image, history);
  }
  return image_array(image);
}

void bind_images(py::module_& m) {
  m.def(
      "render",
      [](const FrameValue& frame, const SceneHandle& scene, const std::vector<std::string>& set) {
        SceneHandle s = scene_for(frame, scene);
        if (!set.empty()) {
          check_look_overrides(set);
          s = s->with(set);
        }
        render::FrameHistory history;  // the frame alone, as the first of a sequence
        return render_image(frame.frame, s->file.style, &history);
      },
      py::arg("frame"), py::arg("scene") = nullptr, py::arg("set") = std::vector<std::string>{},
      "Draws a frame in a scene's look (default: the frame's own scene) as granmovie render does: "
      "uint8 (height, width, 3). set: look overrides (render.*, species.NAME.color, title, output.layout). "
      "A look that depends on earlier frames (clusters, an automatic colour range, running means) sees "
      "this frame alone: RunFile.render(k) draws a stored frame with its history.");
  m.def(
      "write_png",
      [](const py::array& image, const std::filesystem::path& path) {
        const render::Image picture = image_of(image);
        const py::gil_scoped_release unlocked;
        as_file_failure([&] { render::write_png(path, picture); });
      },
      py::arg("image"), py::arg("path"), "Writes a uint8 (H, W, 3) or (H, W, 4) image as PNG (written whole, or not at all).");
  m.def(
      "read_png",
      [](const std::filesystem::path& path) {
        require_file(path, "PNG file");
        render::Image picture;
        {
          const py::gil_scoped_release unlocked;
          picture = as_file_failure([&] { return render::read_png(path); });
        }
        return image_array(picture);
      },
      py::arg("path"), "Reads any 8- or 16-bit PNG as uint8 (H, W, 3) (alpha dropped).");

  py::class_<render::Comparison>(m, "Comparison", "What compare_images finds (granmovie compare's numbers).")
      .def_readonly("same_size", &render::Comparison::same_size)
      .def_readonly("rms", &render::Comparison::rms, "over all channels, levels")
      .def_readonly("max_difference", &render::Comparison::max_difference, "levels")
      .def_readonly("bad_pixels", &render::Comparison::bad_pixels, "pixels with a channel off by more than the threshold")
      .def("__getitem__",
           [](const render::Comparison& c, const std::string& key) -> py::object {
             if (key == "same_size") return py::bool_(c.same_size);
             if (key == "rms") return py::float_(c.rms);
             if (key == "max_difference") return py::int_(c.max_difference);
             if (key == "bad_pixels") return py::int_(c.bad_pixels);
             throw py::key_error(key);
           })
      .def("__repr__", [](const render::Comparison& c) {
        std::ostringstream out;
        out << "<granmovie.Comparison rms = " << c.rms << ", max_difference = " << c.max_difference
            << ", bad_pixels = " << c.bad_pixels << (c.same_size ? "" : ", sizes differ") << ">";
        return out.str();
      });
  m.def(
      "compare_images",
      [](const py::array& expected, const py::array& actual, int threshold) {
        if (threshold < 0 || threshold > 255) throw py::value_error("threshold: expected 0 to 255 levels");
        const render::Image a = image_of(expected), b = image_of(actual);
        return render::compare_images(a, b, threshold);
      },
      py::arg("expected"), py::arg("actual"), py::arg("threshold") = 32,
      "Compares two images as granmovie compare does: a pixel is bad when a channel differs by more than "
      "threshold levels.");
  m.def(
      "difference_image",
      [](const py::array& expected, const py::array& actual, int threshold) {
        if (threshold < 0 || threshold > 255) throw py::value_error("threshold: expected 0 to 255 levels");
        return image_array(render::difference_image(image_of(expected), image_of(actual), threshold));
      },
      py::arg("expected"), py::arg("actual"), py::arg("threshold") = 32,
      "Where two images differ (granmovie compare --diff): the expected image faded, bad pixels red, "
      "smaller differences orange.");

  py::class_<Movie>(m, "Movie",
                    "A movie (.mp4/.mkv/.mov H.264, or .gif) in a scene's movie look, frame by frame: "
                    "with gm.Movie(path, scene) as movie: movie.add(frame).")
      .def(py::init<const std::filesystem::path&, SceneHandle, std::optional<double>>(), py::arg("path"),
           py::arg("scene"), py::arg("fps") = py::none(),
           "Opens the movie (written as PATH.partial until closed); fps: default the scene's output.fps.")
      .def("add", &Movie::add_frame, py::arg("frame"), "Draws a frame as the scene's movie does and adds it.")
      .def("add", &Movie::add_image, py::arg("image"), "Adds a picture of the movie's size, uint8 (H, W, 3).")
      .def("close", &Movie::close, py::arg("complete") = true,
           "Finishes the movie and returns its path (complete=False: keeps the .partial name).")
      .def_property_readonly("frames", [](const Movie& mv) { return mv.count; })
      .def_property_readonly("size", [](const Movie& mv) {
        const auto s = render::page_size(mv.style);
        return std::array{s.width, s.height};
      }, "(width, height) of its frames, px")
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](Movie& mv, const py::object& type, const py::object&, const py::object&) {
        mv.close(type.is_none());
        return false;
      });
}

}  // namespace granmovie::python
