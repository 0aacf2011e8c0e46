// Movie speed and size: for each libx264 preset x CRF, encode frames per
// second, bytes per frame and PSNR against the rendered frames (1024^2, the
// paper's clustering scene at r = 0.6); then end to end (simulate + render +
// encode) frames per second, in line and with rendering and encoding on a
// second thread. Prints tables; asserts nothing.
//
// With --run RUN.h5: the frames of that run instead (tools/bench/movie_defaults
// runs the quickstart clustering movie), drawn in its movie's look (size,
// colours, the time and title), each frame once, through a FrameHistory as
// `granmovie movie` draws them; the table is then preset x CRF x tune (none,
// animation, stillimage) with the whole movie's size in MB, and the GIF's
// palette built from the movie's colours against the fixed 3-3-2 palette.
// PSNR is against the rendered frames (the PNGs `render --all` writes hold
// the same pixels).
//
//   build/bin/bench_movie [--frames N]
//   build/bin/bench_movie --run RUN.h5 [--presets a,b,...] [--crfs 18,23,...] [--tunes none,animation,...] [--gif-frames N]

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>
#include <thread>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/frame_history.hpp"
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
  auto scene = scene::load_scene_file(GRANMOVIE_SOURCE_DIR "/assets/scenes/paper/r0.60_T1.toml").physics;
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

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Encodes `images` with `options` into `path`: encode frames per second, and
// the file's bytes, mean and least PSNR of its decoded frames against the images.
struct Encoded {
  double fps = 0, mean_db = 0, min_db = 99;
  std::uintmax_t bytes = 0;
};
Encoded encode(const std::vector<render::Image>& images, const std::filesystem::path& path,
               const render::MovieOptions& options) {
  Encoded e;
  const auto t = clock_type::now();
  {
    render::MovieEncoder movie(path, images.front().width, images.front().height, options);
    for (const auto& img : images) movie.add(img);
    movie.finish();
  }
  e.fps = static_cast<double>(images.size()) / seconds_since(t);
  e.bytes = std::filesystem::file_size(path);
  const auto decoded = render::read_movie(path);
  double sum = 0;
  for (std::size_t k = 0; k < images.size() && k < decoded.frames.size(); ++k) {
    // H.264 pads odd sizes: compare the image's own pixels.
    render::Image d = decoded.frames[k];
    if (d.width != images[k].width || d.height != images[k].height) {
      render::Image cropped(images[k].width, images[k].height);
      for (int y = 0; y < cropped.height; ++y)
        std::memcpy(cropped.pixel(0, y), d.pixel(0, y), static_cast<std::size_t>(cropped.width) * 4);
      d = std::move(cropped);
    }
    const double p = render::psnr(images[k], d);
    sum += p;
    e.min_db = std::min(e.min_db, p);
  }
  if (decoded.frames.size() != images.size()) e.min_db = 0;  // frames lost: never a good row
  e.mean_db = sum / static_cast<double>(images.size());
  std::filesystem::remove(path);
  return e;
}

int run_file_table(int argc, char** argv) {
  std::string run_path, presets = "ultrafast,superfast,veryfast,faster,fast,medium", crfs = "18,23,28",
                        tunes = "none,animation,stillimage";
  int gif_frames = 100;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool has = k + 1 < argc;
    if (a == "--run" && has) run_path = argv[++k];
    else if (a == "--presets" && has) presets = argv[++k];
    else if (a == "--crfs" && has) crfs = argv[++k];
    else if (a == "--tunes" && has) tunes = argv[++k];
    else if (a == "--gif-frames" && has) gif_frames = std::atoi(argv[++k]);
    else {
      std::fprintf(stderr, "bench_movie: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  const io::RunReader run(run_path);
  render::RenderStyle style = run.scene().style;
  style.overlay = run.scene().output.overlay;
  style.title = run.scene().title;
  const double fps = run.scene().output.movie_options.fps;
  render::Renderer renderer;
  render::FrameHistory history;
  std::vector<render::Image> images;
  const auto t = clock_type::now();
  for (std::size_t k = 0; k < run.frame_times().size(); ++k) {
    images.emplace_back();
    renderer.render(run.frame(k), style, images.back(), &history);
  }
  std::printf("%zu frames of %s, %dx%d px, %.0f frames/s (%.1f s of movie); read + render %.1f ms per frame\n\n",
              images.size(), run_path.c_str(), images.front().width, images.front().height, fps,
              static_cast<double>(images.size()) / fps, 1e3 * seconds_since(t) / static_cast<double>(images.size()));
  const granmovie::test::TempDir scratch("bench-movie");
  std::printf("| preset | CRF | tune | MB | encode fps | PSNR mean (dB) | PSNR min (dB) |\n|---|---:|---|---:|---:|---:|---:|\n");
  for (const auto& preset : split(presets))
    for (const auto& crf : split(crfs))
      for (const auto& tune : split(tunes)) {
        render::MovieOptions options;
        options.fps = fps;
        options.preset = preset;
        options.crf = std::stoi(crf);
        options.tune = tune;
        const Encoded e = encode(images, scratch / "bench.mp4", options);
        std::printf("| %s | %s | %s | %.2f | %.0f | %.1f | %.1f |\n", preset.c_str(), crf.c_str(), tune.c_str(),
                    static_cast<double>(e.bytes) / 1e6, e.fps, e.mean_db, e.min_db);
        std::fflush(stdout);
      }
  // GIF: the first gif_frames frames (a GIF of the whole movie is tens of MB either way).
  if (gif_frames > 0) {
    std::vector<render::Image> first(images.begin(), images.begin() + std::min<std::ptrdiff_t>(gif_frames, static_cast<std::ptrdiff_t>(images.size())));
    std::printf("\nGIF, the first %zu frames:\n\n| palette | MB | encode fps | PSNR mean (dB) | PSNR min (dB) |\n|---|---:|---:|---:|---:|\n",
                first.size());
    for (const bool fixed : {true, false})
      for (const char* dither : {"none", "bayer"}) {
        if (fixed && std::strcmp(dither, "none")) continue;
        render::MovieOptions options;
        options.fps = fps;
        options.gif_fixed_palette = fixed;
        options.gif_dither = dither;
        const Encoded e = encode(first, scratch / "bench.gif", options);
        std::printf("| %s | %.2f | %.0f | %.1f | %.1f |\n",
                    fixed ? "fixed 3-3-2" : (std::string("palettegen, paletteuse dither=") + dither).c_str(),
                    static_cast<double>(e.bytes) / 1e6, e.fps, e.mean_db, e.min_db);
        std::fflush(stdout);
      }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "--run")) return run_file_table(argc, argv);
  int frames = 60;
  if (argc == 3 && !std::strcmp(argv[1], "--frames")) {
    frames = std::atoi(argv[2]);
  } else if (argc != 1) {
    std::fprintf(stderr,
                 "usage: bench_movie [--frames N]\n"
                 "       bench_movie --run RUN.h5 [--presets a,b,...] [--crfs 18,23,...] [--tunes none,animation,...] "
                 "[--gif-frames N]\n");
    return 2;
  }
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
