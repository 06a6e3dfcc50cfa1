// Counts heap allocations in a test binary by replacing the global operator new (malloc-based).
// Include it in exactly ONE translation unit of a test binary: replacement allocation functions
// may not be inline, so a second inclusion in the same binary is a duplicate definition.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace curvetrack::test {
inline std::atomic<long> g_allocations{0};  // allocations made so far by this process
}  // namespace curvetrack::test

// The replacements pair malloc with free; GCC (at -O1, where it inlines them into gtest's
// `new TestClass`) takes the builtin operator new for the allocator and warns of a mismatch.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size)
{
  ++curvetrack::test::g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
