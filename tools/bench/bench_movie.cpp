// Movie speed and size: for each libx264 preset x CRF, encode frames per
// second, bytes per frame and PSNR against the rendered frames (1024^2, the
// paper's clustering scene at r = 0.6); then end to end (simulate + render +
// encode) frames per second, in line and with rendering and encoding on a
// second thread. Prints tables; asserts nothing.
//
//   build/bin/bench_movie [--frames N]

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>

#include "granmovie/render/movie_encoder.hpp"
#include "granmovie/render/movie_reader.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
using clock_type = std::chrono::steady_clock;

namespace {

double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

sim::Scene clustering_scene(int frames) {
  auto scene = scene::load_scene_file("assets/scenes/paper/r0.60_T1.toml").physics;
  scene.warmup = 1.0;
  scene.frame_interval = 0.02;
  scene.duration = 0.02 * (frames - 1);
  scene.profiles.reset();
  scene.series_interval.reset();
  return scene;
}

// Simulate, render and encode; with `threaded`, rendering and encoding run on
// a second thread fed through a small queue of frames.
double end_to_end_fps(const sim::Scene& scene, bool threaded, const std::filesystem::path& path) {
  sim::Simulation simulation(scene);
  simulation.run_until(scene.warmup - 1e-9);  // the warm-up is not part of the movie's cost
  render::Renderer renderer;
  render::RenderStyle style;
  render::MovieEncoder movie(path, style.width, style.height);
  const auto start = clock_type::now();
  if (!threaded) {
    sim::RunCallbacks callbacks;
    render::Image image;  // reused from frame to frame, as `granmovie run` does
    callbacks.frame = [&](const Frame& f) {
      renderer.render(f, style, image);
      movie.add(image);
    };
    simulation.run(callbacks);
  } else {
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Frame> queue;
    bool done = false;
    std::thread worker([&] {
      // The renderer's GL context belongs to this thread.
      render::Renderer own;
      render::Image image;
      while (true) {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return done || !queue.empty(); });
        if (queue.empty()) return;
        Frame f = std::move(queue.front());
        queue.pop_front();
        lock.unlock();
        changed.notify_all();
        own.render(f, style, image);
        movie.add(image);
      }
    });
    sim::RunCallbacks callbacks;
    callbacks.frame = [&](const Frame& f) {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return queue.size() < 4; });
      queue.push_back(f);
      changed.notify_all();
    };
    simulation.run(callbacks);
    {
      std::lock_guard lock(mutex);
      done = true;
    }
    changed.notify_all();
    worker.join();
  }
  movie.finish();
  return static_cast<double>(movie.frames()) / seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  if (argc == 3 && !std::strcmp(argv[1], "--frames")) frames = std::atoi(argv[2]);
  const auto scene = clustering_scene(frames);
  const granmovie::test::TempDir scratch("bench-movie");
  const auto path = scratch / "bench.mp4";

  // The frames, simulated and rendered once.
  std::vector<Frame> stored;
  sim::Simulation simulation(scene);
  sim::RunCallbacks callbacks;
  callbacks.frame = [&](const Frame& f) { stored.push_back(f); };
  auto t = clock_type::now();
  simulation.run(callbacks);
  const double simulate_s = seconds_since(t);
  render::Renderer renderer;
  render::RenderStyle style;
  std::vector<render::Image> images;
  for (const auto& f : stored) images.push_back(renderer.render(f, style));
  // Timed apart from the storing above, whose fresh 4 MB images page-fault.
  render::Image image;
  t = clock_type::now();
  for (const auto& f : stored) renderer.render(f, style, image);
  const double render_ms = 1e3 * seconds_since(t) / static_cast<double>(images.size());
  std::printf("%zu frames of %s at 1024^2: render %.1f ms per frame; simulation %.2f s (warm-up included)\n\n",
              images.size(), "r0.60_T1", render_ms, simulate_s);

  std::printf("| preset | CRF | encode fps | bytes/frame | PSNR mean (dB) | PSNR min (dB) |\n|---|---:|---:|---:|---:|---:|\n");
  for (const char* preset : {"ultrafast", "superfast", "veryfast", "faster", "medium"})
    for (int crf : {18, 23, 28}) {
      render::MovieOptions options;
      options.preset = preset;
      options.crf = crf;
      t = clock_type::now();
      {
        render::MovieEncoder movie(path, style.width, style.height, options);
        for (const auto& img : images) movie.add(img);
        movie.finish();
      }
      const double fps = static_cast<double>(images.size()) / seconds_since(t);
      const auto bytes = std::filesystem::file_size(path);
      const auto decoded = render::read_movie(path);
      double sum = 0, low = 99;
      for (std::size_t k = 0; k < images.size() && k < decoded.frames.size(); ++k) {
        const double p = render::psnr(images[k], decoded.frames[k]);
        sum += p;
        low = std::min(low, p);
      }
      std::printf("| %s | %d | %.0f | %.0f | %.1f | %.1f |\n", preset, crf, fps,
                  static_cast<double>(bytes) / static_cast<double>(images.size()), sum / static_cast<double>(images.size()), low);
      std::fflush(stdout);
    }

  std::printf("\n| end to end (simulate + render + encode, default ultrafast CRF 18) | frames/s |\n|---|---:|\n");
  std::printf("| in line | %.1f |\n", end_to_end_fps(scene, false, path));
  std::printf("| render + encode on a second thread | %.1f |\n", end_to_end_fps(scene, true, path));
  std::filesystem::remove(path);
}
