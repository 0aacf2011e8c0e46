#pragma once
// prefetch_line: asks for the cache line of an address ahead of its use.
//
// Not __builtin_prefetch alone: a prefetch has no observable effect, and
// GCC 12 at -O2 deletes code that does nothing else. A nested loop over a
// neighbourhood's cells that only prefetched their records compiled to
// nothing (seen in the disassembly of the look-ahead, and in a four-line
// file), while a flat loop over a list kept its prefetches. An asm statement
// marked volatile is kept where it is written. A prefetch never faults, so
// any address may be asked for.

#include <cstdint>

namespace granmovie::sim {

inline void prefetch_line(const void* address) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(address)));
#else
  __builtin_prefetch(address);
#endif
}

// The lines of an object that may straddle two (a 32-byte record in an
// array aligned to 16 bytes does, every other one).
template <class T>
inline void prefetch_object(const T& object) {
  const auto* first = reinterpret_cast<const char*>(&object);
  const char* last = first + sizeof(T) - 1;
  prefetch_line(first);
  if ((reinterpret_cast<std::uintptr_t>(first) ^ reinterpret_cast<std::uintptr_t>(last)) >= 64) prefetch_line(last);
}

}  // namespace granmovie::sim
