// WordVectors::Convert: the package's 300 MB JSON read as a stream of SAX events
// (nlohmann::json::sax_parse), so only the kept vectors are held in memory.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

#include "core/atomic_file.h"
#include "perception/word_vectors.h"
#include "perception/word_vectors_format.h"

namespace seekbench::perception {
namespace {

struct Entry {
  std::string word;
  std::uint32_t rank;
  std::vector<float> v;
};

// Reads {"dimensions": D, ..., "vectors": {"word": [x_1..x_D, norm, rank], ...}, ...}.
class WinkHandler : public nlohmann::json::json_sax_t {
 public:
  explicit WinkHandler(const std::unordered_set<std::string>* keep) : keep_(keep) {}

  bool null() override { return Value(0); }
  bool boolean(bool) override { return Value(0); }
  bool number_integer(number_integer_t v) override { return Value(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return Value(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return Value(v); }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    ++depth_;
    in_vectors_ = depth_ == 2 && top_key_ == "vectors";
    return true;
  }
  bool end_object() override {
    if (depth_ == 2) in_vectors_ = false;
    --depth_;
    return true;
  }
  bool key(string_t& k) override {
    if (depth_ == 1) top_key_ = k;
    if (depth_ == 2 && in_vectors_) word_ = k;
    return true;
  }
  bool start_array(std::size_t) override {
    ++depth_;
    numbers_.clear();
    return true;
  }
  bool end_array() override {
    if (depth_ == 3 && in_vectors_) Finish();
    --depth_;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    error_ = "byte " + std::to_string(position) + ": " + ex.what();
    return false;
  }

  int dimensions{0};
  std::vector<Entry> entries;
  int zero_vectors{0};
  std::string error_;

 private:
  bool Value(double v) {
    if (depth_ == 1 && top_key_ == "dimensions") dimensions = static_cast<int>(v);
    if (depth_ == 3 && in_vectors_) numbers_.push_back(v);
    return true;
  }
  void Finish() {
    if (dimensions <= 0) {
      error_ = "\"vectors\" before \"dimensions\"";
      return;
    }
    if (static_cast<int>(numbers_.size()) < dimensions + 2) {
      error_ = "vector of '" + word_ + "' has " + std::to_string(numbers_.size()) +
               " numbers, expected " + std::to_string(dimensions + 2) + " (dimensions, norm, rank)";
      return;
    }
    if (keep_ && !keep_->count(word_)) return;
    Entry e{word_, static_cast<std::uint32_t>(numbers_[dimensions + 1]), {}};
    double norm = 0;
    for (int i = 0; i < dimensions; ++i) norm += numbers_[i] * numbers_[i];
    norm = std::sqrt(norm);
    if (norm < 1e-9) {
      ++zero_vectors;
      return;
    }
    e.v.resize(dimensions);
    for (int i = 0; i < dimensions; ++i) e.v[i] = static_cast<float>(numbers_[i] / norm);
    entries.push_back(std::move(e));
  }

  const std::unordered_set<std::string>* keep_;
  int depth_{0};
  bool in_vectors_{false};
  std::string top_key_, word_;
  std::vector<double> numbers_;
};

void Pad(std::ofstream& out, std::uint64_t* at, std::uint64_t align) {
  static const char zeros[64] = {};
  const std::uint64_t pad = (align - *at % align) % align;
  out.write(zeros, static_cast<std::streamsize>(pad));
  *at += pad;
}

}  // namespace

void WordVectors::Convert(const std::string& json_path, const std::string& out_path,
                          const std::vector<std::string>& vocabulary,
                          const std::string& provenance) {
  std::ifstream in(json_path, std::ios::binary);
  if (!in) throw std::runtime_error(json_path + ": cannot open the word-vector JSON");
  std::unordered_set<std::string> keep(vocabulary.begin(), vocabulary.end());
  WinkHandler handler(vocabulary.empty() ? nullptr : &keep);
  const bool ok = nlohmann::json::sax_parse(in, &handler);
  if (!handler.error_.empty() || !ok) {
    throw std::runtime_error(json_path + ": " +
                             (handler.error_.empty() ? "malformed JSON" : handler.error_));
  }
  if (handler.dimensions <= 0) throw std::runtime_error(json_path + ": no \"dimensions\" key");
  if (handler.entries.empty()) {
    throw std::runtime_error(json_path + ": no vectors" +
                             (vocabulary.empty() ? "" : " for the words asked for"));
  }
  auto& entries = handler.entries;
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.word < b.word; });
  entries.erase(std::unique(entries.begin(), entries.end(),
                            [](const Entry& a, const Entry& b) { return a.word == b.word; }),
                entries.end());

  WordVectorHeader h{};
  std::copy(std::begin(kWordVectorMagic), std::end(kWordVectorMagic), h.magic);
  h.version = kWordVectorVersion;
  h.dimensions = static_cast<std::uint32_t>(handler.dimensions);
  h.count = entries.size();
  std::vector<std::uint32_t> index{0};
  for (const auto& e : entries) index.push_back(index.back() + e.word.size());
  h.names_offset = sizeof(WordVectorHeader);
  h.names_bytes = index.back();
  h.index_offset = (h.names_offset + h.names_bytes + 3) / 4 * 4;
  h.rank_offset = h.index_offset + index.size() * 4;
  h.matrix_offset = (h.rank_offset + entries.size() * 4 + 63) / 64 * 64;
  h.provenance_offset = h.matrix_offset + entries.size() * h.dimensions * sizeof(float);
  h.provenance_bytes = static_cast<std::uint32_t>(provenance.size());

  AtomicFile file(out_path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(out_path + ": cannot write");
    std::uint64_t at = 0;
    out.write(reinterpret_cast<const char*>(&h), sizeof(h));
    at += sizeof(h);
    for (const auto& e : entries)
      out.write(e.word.data(), static_cast<std::streamsize>(e.word.size()));
    at += h.names_bytes;
    Pad(out, &at, 4);
    out.write(reinterpret_cast<const char*>(index.data()),
              static_cast<std::streamsize>(index.size() * 4));
    for (const auto& e : entries) out.write(reinterpret_cast<const char*>(&e.rank), 4);
    at += index.size() * 4 + entries.size() * 4;
    Pad(out, &at, 64);
    for (const auto& e : entries) {
      out.write(reinterpret_cast<const char*>(e.v.data()),
                static_cast<std::streamsize>(e.v.size() * sizeof(float)));
    }
    out.write(provenance.data(), static_cast<std::streamsize>(provenance.size()));
    if (!out.flush()) throw std::runtime_error(out_path + ": write failed (disk full?)");
  }
  file.Commit();
}

}  // namespace seekbench::perception
