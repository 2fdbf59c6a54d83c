#pragma once
/// \file row_decoder.hpp
/// The neighbour list's 16-bit row encoding (VerletList): encode_entry writes one entry and
/// decode_row_words expands a row back into 32-bit indices.
/// Each word w != 0 is the neighbour base + w; a word 0 is an escape followed by the index in
/// two words, high first. Rows are decoded twice a step (density and force passes), so the
/// common case, sixteen words without an escape, is one widening add of sixteen lanes, and so
/// are the row's last fifteen words or fewer when they hold none; a block that holds an escape
/// goes one entry at a time up to and past it.

#include <cstddef>
#include <cstdint>

namespace magsph {

/// Words that neighbour j of particle i (j > i) takes in the encoding: 1, or 3 with an escape.
inline std::size_t encoded_words(std::size_t i, std::uint32_t j) noexcept {
  return j - i <= 0xffff ? 1 : 3;
}

/// Writes the encoding of neighbour j of particle i (j > i) at \p out; returns the word after.
inline std::uint16_t* encode_entry(std::uint16_t* out, std::size_t i, std::uint32_t j) noexcept {
  const std::size_t delta = j - i;
  if (delta <= 0xffff) {
    *out++ = static_cast<std::uint16_t>(delta);
  } else {
    *out++ = 0;
    *out++ = static_cast<std::uint16_t>(j >> 16);
    *out++ = static_cast<std::uint16_t>(j & 0xffff);
  }
  return out;
}

/// Decodes the words [\p u, \p end) of a row whose particle is \p base into \p out (room for
/// one entry a word). Returns the number of entries written.
inline std::size_t decode_row_words(const std::uint16_t* u, const std::uint16_t* const end,
                                    const std::uint32_t base, std::uint32_t* out) noexcept {
  constexpr std::ptrdiff_t kBlock = 16;
  std::size_t m = 0;
  // Whether the next n words hold no escape: a min reduction, which vectorises (a flag does not).
  auto no_escape = [&](std::ptrdiff_t n) {
    std::uint16_t smallest = 0xffff;
    for (std::ptrdiff_t k = 0; k < n; ++k)
      smallest = u[k] < smallest ? u[k] : smallest;
    return smallest != 0;
  };
  auto widen = [&](std::ptrdiff_t n) { // n entries without an escape in one pass
    for (std::ptrdiff_t k = 0; k < n; ++k)
      out[m + static_cast<std::size_t>(k)] = base + u[k];
    m += static_cast<std::size_t>(n);
    u += n;
  };
  auto one_entry = [&] {
    const std::uint16_t delta = *u++;
    if (delta != 0) {
      out[m++] = base + delta;
    } else {
      out[m++] = static_cast<std::uint32_t>(u[0]) << 16 | u[1];
      u += 2;
    }
  };
  while (end - u >= kBlock) {
    if (no_escape(kBlock))
      widen(kBlock);
    else // up to and past the escape, then blocks again
      one_entry();
  }
  // The row's last words: one pass again when they hold no escape.
  if (no_escape(end - u))
    widen(end - u);
  while (u != end)
    one_entry();
  return m;
}

/// The number of entries in the words [\p u, \p end) of a row, without decoding it: a word
/// each, less two for each escape (a row without a zero word holds none).
inline std::size_t count_row_entries(const std::uint16_t* u,
                                     const std::uint16_t* const end) noexcept {
  const auto words = static_cast<std::size_t>(end - u);
  std::uint16_t smallest = 0xffff;
  for (const std::uint16_t* w = u; w != end; ++w)
    smallest = *w < smallest ? *w : smallest;
  if (smallest != 0)
    return words;
  std::size_t m = 0;
  while (u != end) {
    u += *u == 0 ? 3 : 1;
    ++m;
  }
  return m;
}

} // namespace magsph
