#pragma once
// HGMF_ASSERT checks internal invariants in debug builds (a failure is a bug, not bad
// input); bad input is reported by throwing hgmf::InputError instead.
#include <cstdio>
#include <cstdlib>

#ifndef NDEBUG
#define HGMF_ASSERT(condition)                                                             \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "%s:%d: internal error: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (false)
#else
#define HGMF_ASSERT(condition) ((void)0)
#endif
