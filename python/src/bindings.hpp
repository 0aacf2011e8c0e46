#pragma once
// The Python module's shared pieces: the values it hands to Python (a scene,
// a frame with the scene it belongs to) and NumPy arrays over C++ vectors.
//
// Arrays are never copied element by element into Python objects, and a
// large frame is never copied twice: a frame's arrays are views of its own
// vectors, kept alive by the Python object they belong to (read-only, for a
// frame is a value: a changed copy is made with np.array and gm.Frame);
// arrays computed here (a frame's per-disk radius) own their vector through
// a capsule. A new optional field of Frame or of a run file is one more
// property made with view() or owned().

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/scene/scene_file.hpp"

namespace granmovie::python {

namespace py = pybind11;

// A scene as Python sees it: the loaded file, and how it was loaded, so that
// a variant (render(..., set=[...])) is loaded the same way with more overrides.
struct SceneValue {
  scene::SceneFile file;
  std::optional<std::filesystem::path> path;  // none: parsed from text (a run file's scene)
  std::vector<std::string> overrides;
  scene::Quality quality = scene::Quality::Paper;

  // This scene with more overrides (throws SceneError).
  std::shared_ptr<SceneValue> with(const std::vector<std::string>& more) const;
};
using SceneHandle = std::shared_ptr<SceneValue>;

// A frame, and the scene it was made from (null when built in Python
// without one): its pictures need the scene's look.
struct FrameValue {
  Frame frame;
  SceneHandle scene;
};
using FrameHandle = std::shared_ptr<FrameValue>;

// A read-only array over `data` (shape given, C order), kept alive by `owner`.
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), {}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, py::handle owner) {
  return view(v.data(), {static_cast<py::ssize_t>(v.size())}, owner);
}
// A view of the whole vector as `shape`, which must hold exactly its values.
template <class T>
py::array shaped(const std::vector<T>& v, std::vector<py::ssize_t> shape, py::handle owner) {
  py::ssize_t n = 1;
  for (auto d : shape) n *= d;
  if (n != static_cast<py::ssize_t>(v.size()))
    throw std::logic_error("an array of " + std::to_string(v.size()) + " values is not of the shape expected");
  return view(v.data(), std::move(shape), owner);
}
// (N, 2) over a vector of pairs (std::array<double, 2> has no padding).
inline py::array view(const std::vector<std::array<double, 2>>& v, py::handle owner) {
  static_assert(sizeof(std::array<double, 2>) == 2 * sizeof(double));
  return view(reinterpret_cast<const double*>(v.data()), {static_cast<py::ssize_t>(v.size()), 2}, owner);
}

// An array that owns its vector (moved in, never copied).
template <class T>
py::array owned(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array(py::dtype::of<T>(), std::move(shape), {}, heap->data(), owner);
}
template <class T>
py::array owned(std::vector<T>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return owned(std::move(v), {n});
}

// Each file's part of the module, in the order they are defined.
void bind_errors(py::module_& m);
void bind_scenes(py::module_& m);
void bind_frames(py::module_& m);
void bind_simulations(py::module_& m);
void bind_run_files(py::module_& m);
void bind_images(py::module_& m);

// The frame as a Python gm.Frame.
py::object frame_object(Frame frame, SceneHandle scene);

}  // namespace granmovie::python
