// The neighbour list's row decoding against an entry-by-entry reference, with escapes at every
// position of a sixteen-word block, straddling blocks and in the row's tail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "magsph/neighbour/row_decoder.hpp"

namespace magsph {
namespace {

struct EncodedRow {
  std::vector<std::uint16_t> words;
  std::vector<std::uint32_t> entries; // what the words decode to
};

// A row of \p n entries of particle \p base; entries listed in \p escaped are written in full.
EncodedRow encode(std::uint32_t base, std::size_t n, const std::vector<std::size_t>& escaped,
                  std::mt19937_64& rng) {
  EncodedRow row;
  std::uniform_int_distribution<std::uint32_t> near(1, 65535), far(65536, 1u << 30);
  for (std::size_t e = 0; e < n; ++e) {
    const bool full = std::find(escaped.begin(), escaped.end(), e) != escaped.end();
    const std::uint32_t j = full ? base + far(rng) : base + near(rng);
    row.entries.push_back(j);
    if (full) {
      row.words.insert(row.words.end(), {0, static_cast<std::uint16_t>(j >> 16),
                                         static_cast<std::uint16_t>(j & 0xffffu)});
    } else {
      row.words.push_back(static_cast<std::uint16_t>(j - base));
    }
  }
  return row;
}

std::vector<std::uint32_t> decode(const EncodedRow& row, std::uint32_t base) {
  // Sentinels past the row: the decoder must write neither more nor fewer entries.
  std::vector<std::uint32_t> out(row.words.size() + 4, 0xdeadbeefu);
  const std::size_t m =
      decode_row_words(row.words.data(), row.words.data() + row.words.size(), base, out.data());
  for (std::size_t k = m; k < out.size(); ++k)
    EXPECT_EQ(out[k], 0xdeadbeefu) << "written past the row's " << m << " entries";
  out.resize(m);
  return out;
}

TEST(RowDecoder, RowsWithoutEscapesOfEveryLengthUpTo100) {
  std::mt19937_64 rng(1);
  for (std::size_t n = 0; n <= 100; ++n) {
    const EncodedRow row = encode(1000, n, {}, rng);
    EXPECT_EQ(decode(row, 1000), row.entries) << "length " << n;
  }
}

TEST(RowDecoder, OneEscapeAtEveryPositionOfRowsOf61) {
  // 61 entries: three whole blocks and a tail of 13; the escape's two index words then
  // straddle the next block wherever it falls at a block's end.
  std::mt19937_64 rng(2);
  for (std::size_t e = 0; e < 61; ++e) {
    constexpr std::uint32_t kBase = 2'000'000'000u; // base + 2^30 still fits in 32 bits
    const EncodedRow row = encode(kBase, 61, {e}, rng);
    EXPECT_EQ(decode(row, kBase), row.entries) << "escape at " << e;
  }
}

TEST(RowDecoder, SeveralEscapesTogetherAndApart) {
  std::mt19937_64 rng(3);
  const std::vector<std::vector<std::size_t>> cases = {
      {0, 1, 2}, {14, 15, 16}, {15, 31, 47}, {5, 40, 60}, {0, 20, 21, 22, 23, 24, 59, 60}};
  for (const auto& escaped : cases) {
    const EncodedRow row = encode(7, 61, escaped, rng);
    EXPECT_EQ(decode(row, 7), row.entries);
  }
  std::vector<std::size_t> every(40);
  std::iota(every.begin(), every.end(), std::size_t{0});
  const EncodedRow all = encode(7, 40, every, rng);
  EXPECT_EQ(decode(all, 7), all.entries);
}

TEST(RowDecoder, CountsARowsEntriesWithoutDecodingIt) {
  // count_row_entries, which the balanced split takes, against the decoder: rows without
  // escapes, with escapes here and there, and escapes whose index words are zero themselves.
  std::mt19937_64 rng(4);
  const std::vector<std::vector<std::size_t>> cases = {{}, {0}, {60}, {15, 16}, {3, 30, 31, 59}};
  for (const auto& escaped : cases) {
    const EncodedRow row = encode(11, 61, escaped, rng);
    EXPECT_EQ(count_row_entries(row.words.data(), row.words.data() + row.words.size()),
              row.entries.size());
  }
  // j = 2^17 from particle 0: the escape's words are 0, 2, 0, and j = 2^16 + 5 from 0 and
  // j = 2^16 from 0 with a plain entry between them.
  const std::vector<std::uint16_t> zeros = {0, 2, 0, 9, 0, 1, 5, 0, 1, 0};
  EXPECT_EQ(count_row_entries(zeros.data(), zeros.data() + zeros.size()), 4U);
  EXPECT_EQ(count_row_entries(zeros.data(), zeros.data()), 0U);
}

} // namespace
} // namespace magsph
