#pragma once
/// \file intrinsics.hpp
/// <immintrin.h>, for the headers that use AVX-512 intrinsics (neighbour_gather.hpp,
/// pair_lanes.hpp, fluid_pair_term.hpp). GCC 12's _mm512_undefined_pd(), inside the unpack
/// and insert intrinsics, trips -Wmaybe-uninitialized and, depending on what is inlined where,
/// -Wuninitialized at the intrinsics' own lines (false positives), so the header is included
/// with those two warnings off, and only here: a first inclusion elsewhere would bring it in
/// without.

#if defined(__x86_64__) || defined(__i386__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif
