// fuzz_run_file: bytes as a run file, through io::RunReader.
//
// The input is written to a scratch file and opened as a run file; then the
// frame times, every frame (at most 16), one frame past the end, profiles()
// and series() are read, each on its own so that a refused frame does not
// hide the profiles. IoError (a damaged or inconsistent file) and SceneError
// (its stored scene) are the documented answers. A finding is anything else:
// another exception, a crash, a sanitizer report, a leak, a hang, a frame
// whose arrays do not match the run's disks or species, or an HDF5
// identifier left open once the reader is gone (the file would stay open).
//
// HDF5 1.10's own defects. Raw bytes reach HDF5's parser of the file format,
// and HDF5 1.10.8 (Debian 12) has defects there that no caller can guard
// against; they would stop every run within seconds and hide what this target
// is for, the reader's own checks. The harness steps around each of them, and
// docs/testing.md lists them:
// - a malformed global heap collection (where variable-length strings are
//   kept: an object of size 0, or one reaching past its collection) makes
//   HDF5 loop forever or read past the collection: such inputs are skipped
//   (return -1) before HDF5 sees them;
// - sizes read from a damaged file are allocated (and often filled) before
//   they are checked: gigabytes for an object header, or for a
//   variable-length string whose stored length is damaged, from a few bytes
//   of input. Here a malloc of more than 512 MB returns null
//   (allocator_may_return_null, max_allocation_size_mb), which HDF5 reports as
//   an error, as it does under the address-space limits of the reliability
//   tests; our own allocations (operator new) of that much still fail loudly;
// - HDF5 leaks what it allocated for an object it fails to open or read
//   (H5Fopen, H5Dopen2, ...): leaks allocated under those calls are
//   suppressed (with full stacks, fast_unwind_on_malloc=0), every other leak
//   is reported, the vlen strings the reader must free among them.
// What remains are crashes inside HDF5 on arguments our code has checked
// (a damaged attribute message decoded past its end, a global heap object
// index or length trusted without a check): tests/fuzz/run_fuzzer.sh tells
// them from findings in our code, logs them and fuzzes on.

#include <hdf5.h>

#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "granmovie/io/run_reader.hpp"

extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1:max_allocation_size_mb=512:fast_unwind_on_malloc=0"; }

extern "C" const char* __lsan_default_suppressions() {
  return "leak:H5Fopen\n"
         "leak:H5Fis_hdf5\n"
         "leak:H5Dopen2\n"
         "leak:H5Gopen2\n"
         "leak:H5Aopen\n"
         "leak:H5Aexists\n"
         "leak:H5Lexists\n"
         "leak:H5Dget_create_plist\n"
         "leak:H5Dget_storage_size\n";
}

namespace {

// Whether every global heap collection in the file ("GCOL", version 1,
// 8-byte lengths as in every run file) is well formed, walked as HDF5 walks
// it (H5HG__cache_heap_deserialize): each object's header, and its data
// padded to 8 bytes, within the collection; the free space (object 0) not
// empty. Anything that looks like a collection is checked, wherever it is.
bool global_heaps_well_formed(const std::uint8_t* data, std::size_t size) {
  const auto u16 = [&](std::size_t at) { return static_cast<std::size_t>(data[at] | (data[at + 1] << 8)); };
  const auto u64 = [&](std::size_t at) {
    std::uint64_t v = 0;
    for (int k = 7; k >= 0; --k) v = (v << 8) | data[at + static_cast<std::size_t>(k)];
    return v;
  };
  for (std::size_t at = 0; at + 4 <= size; ++at) {
    if (std::memcmp(data + at, "GCOL", 4) != 0) continue;
    if (at + 16 > size) return false;
    if (data[at + 4] != 1) continue;  // HDF5 refuses other versions
    const std::uint64_t collection = u64(at + 8);
    if (collection < 16 || collection > size - at) return false;
    for (std::uint64_t p = 16; p + 16 <= collection;) {
      const std::size_t index = u16(at + p);
      const std::uint64_t object = u64(at + p + 8);
      const std::uint64_t room = collection - p;
      std::uint64_t need;
      if (index > 0) {
        if (object > room - 16) return false;
        need = 16 + ((object + 7) & ~std::uint64_t{7});
      } else {
        need = object;
      }
      if (need == 0 || need > room) return false;
      p += need;
    }
  }
  return true;
}

template <class F>
void allowed_errors(F&& f) {
  try {
    f();
  } catch (const granmovie::io::IoError&) {
  } catch (const granmovie::scene::SceneError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace granmovie;
  if (!global_heaps_well_formed(data, size)) return -1;  // HDF5 1.10's defect, above
  const auto& path = fuzz::write_input("fuzz-run-file", "run.h5", data, size);
  allowed_errors([&] {
    const io::RunReader reader(path);
    (void)reader.complete();
    const std::size_t n = reader.particle_count();
    const auto& times = reader.frame_times();
    for (std::size_t k = 0; k < times.size() && k < 16; ++k)
      allowed_errors([&] {
        const Frame f = reader.frame(k);
        if (f.position.size() != n || f.velocity.size() != n || f.species.size() != n)
          fuzz::finding("a frame whose arrays do not match the run's number of disks");
        for (const std::int32_t s : f.species)
          if (s < 0 || static_cast<std::size_t>(s) >= f.species_radius.size())
            fuzz::finding("a frame with a species index outside its species");
      });
    bool refused = false;
    try {
      (void)reader.frame(times.size());
    } catch (const io::IoError&) {
      refused = true;
    }
    if (!refused) fuzz::finding("a frame past the last one was returned");
    allowed_errors([&] { (void)reader.profiles(); });
    allowed_errors([&] { (void)reader.series(); });
  });
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) fuzz::finding("an HDF5 identifier left open after the reader");
  return 0;
}
