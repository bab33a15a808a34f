#pragma once
// The hot scans are compiled once per instruction set and chosen at load
// time (GCC/clang function multi-versioning: an ifunc resolver per function).
// Under ThreadSanitizer the resolver itself is instrumented and runs during
// relocation, before the sanitizer's runtime exists, so the process dies at
// load: that build keeps the baseline version only.

#if defined(__SANITIZE_THREAD__)
#define SWARMTRACK_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SWARMTRACK_THREAD_SANITIZER 1
#endif
#endif

#ifdef SWARMTRACK_THREAD_SANITIZER
#define SWARMTRACK_CPU_CLONES
#else
#define SWARMTRACK_CPU_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
