#pragma once
// prefetch_line: asks for the cache line of an address ahead of its use.
//
// Not __builtin_prefetch: GCC treats that as free of side effects, and its
// dead-code elimination deletes loops, and branches, that do nothing else
// (the prefetches of a neighbourhood's cell records vanished from the
// look-ahead that way, measured by their disassembly). An asm statement
// marked volatile stays where it is written. A prefetch never faults, so
// any address may be asked for.

namespace granmovie::sim {

inline void prefetch_line(const void* address) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(address)));
#else
  __builtin_prefetch(address);
#endif
}

}  // namespace granmovie::sim
