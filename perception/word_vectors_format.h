#pragma once
/// The on-disk header of a word-vector file (perception/word_vectors.h), shared by the
/// converter and the loader.

#include <cstdint>

namespace seekbench::perception {

inline constexpr char kWordVectorMagic[8] = {'S', 'B', 'W', 'V', 0, 0, 0, 0};
inline constexpr std::uint32_t kWordVectorVersion = 1;

struct WordVectorHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t dimensions;
  std::uint64_t count;
  std::uint64_t names_offset, names_bytes;
  std::uint64_t index_offset;       // count + 1 uint32 offsets into the names
  std::uint64_t rank_offset;        // count uint32 frequency ranks
  std::uint64_t matrix_offset;      // count x dimensions float32, unit rows
  std::uint64_t provenance_offset;  // provenance_bytes of text
  std::uint32_t provenance_bytes;
  std::uint32_t reserved;
};
static_assert(sizeof(WordVectorHeader) == 80);

}  // namespace seekbench::perception
