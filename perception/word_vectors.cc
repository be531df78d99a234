#include "perception/word_vectors.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <limits>
#include <queue>
#include <stdexcept>

#include "perception/word_vectors_format.h"

namespace seekbench::perception {

struct WordVectors::Mapping {
  const unsigned char* base{nullptr};
  std::size_t bytes{0};
  WordVectorHeader header{};
  const char* names{nullptr};
  const std::uint32_t* index{nullptr};
  const std::uint32_t* rank{nullptr};
  const float* matrix{nullptr};
  std::string provenance;

  ~Mapping() {
    if (base) munmap(const_cast<unsigned char*>(base), bytes);
  }
  std::string_view word(int i) const {
    return std::string_view(names + index[i], index[i + 1] - index[i]);
  }
};

WordVectors WordVectors::Open(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error(path + ": cannot open word vectors (" + std::strerror(errno) +
                             "); convert them with `seekbench semantics convert`");
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(WordVectorHeader))) {
    close(fd);
    throw std::runtime_error(path + ": not a word-vector file (too short)");
  }
  auto m = std::make_shared<Mapping>();
  m->bytes = static_cast<std::size_t>(st.st_size);
  void* p = mmap(nullptr, m->bytes, PROT_READ, MAP_PRIVATE, fd, 0);
  close(fd);
  if (p == MAP_FAILED) throw std::runtime_error(path + ": mmap failed: " + std::strerror(errno));
  m->base = static_cast<const unsigned char*>(p);
  std::memcpy(&m->header, m->base, sizeof(WordVectorHeader));
  const WordVectorHeader& h = m->header;
  if (std::memcmp(h.magic, kWordVectorMagic, sizeof(h.magic)) != 0) {
    throw std::runtime_error(path + ": not a word-vector file (bad magic)");
  }
  if (h.version != kWordVectorVersion) {
    throw std::runtime_error(path + ": word-vector file version " + std::to_string(h.version) +
                             ", expected " + std::to_string(kWordVectorVersion) +
                             " (convert it again)");
  }
  const std::uint64_t n = h.count, d = h.dimensions;
  if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max()) || d > (1u << 16)) {
    throw std::runtime_error(path + ": word-vector file corrupt (" + std::to_string(n) +
                             " words of " + std::to_string(d) + " dimensions)");
  }
  auto within = [&](std::uint64_t offset, std::uint64_t len) {
    return offset <= m->bytes && len <= m->bytes - offset;
  };
  if (d == 0 || !within(h.names_offset, h.names_bytes) ||
      !within(h.index_offset, (n + 1) * sizeof(std::uint32_t)) ||
      !within(h.rank_offset, n * sizeof(std::uint32_t)) ||
      !within(h.matrix_offset, n * d * sizeof(float)) || h.matrix_offset % alignof(float) != 0 ||
      h.index_offset % alignof(std::uint32_t) != 0 || h.rank_offset % alignof(std::uint32_t) != 0 ||
      !within(h.provenance_offset, h.provenance_bytes)) {
    throw std::runtime_error(path +
                             ": word-vector file truncated or corrupt (sections out of range)");
  }
  m->names = reinterpret_cast<const char*>(m->base + h.names_offset);
  m->index = reinterpret_cast<const std::uint32_t*>(m->base + h.index_offset);
  m->rank = reinterpret_cast<const std::uint32_t*>(m->base + h.rank_offset);
  m->matrix = reinterpret_cast<const float*>(m->base + h.matrix_offset);
  // Every word's bytes inside the names section (a scan of the index, once per open).
  bool ordered = m->index[0] == 0 && m->index[n] == h.names_bytes &&
                 n <= static_cast<std::uint64_t>(std::numeric_limits<int>::max()) &&
                 d <= static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  for (std::uint64_t i = 0; ordered && i < n; ++i) ordered = m->index[i] <= m->index[i + 1];
  if (!ordered) throw std::runtime_error(path + ": word-vector file corrupt (word index)");
  m->provenance.assign(reinterpret_cast<const char*>(m->base + h.provenance_offset),
                       h.provenance_bytes);
  WordVectors out;
  out.m_ = std::move(m);
  return out;
}

int WordVectors::dimensions() const { return static_cast<int>(m_->header.dimensions); }
int WordVectors::size() const { return static_cast<int>(m_->header.count); }
const std::string& WordVectors::provenance() const { return m_->provenance; }
std::string_view WordVectors::Word(int i) const { return m_->word(i); }

std::optional<int> WordVectors::Find(std::string_view word) const {
  int lo = 0, hi = size();
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (m_->word(mid) < word)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < size() && m_->word(lo) == word) return lo;
  return std::nullopt;
}

std::optional<Eigen::VectorXf> WordVectors::Vector(std::string_view word) const {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto i = Find(lower);
  if (!i) return std::nullopt;
  return Eigen::Map<const Eigen::VectorXf>(m_->matrix + std::size_t(*i) * dimensions(),
                                           dimensions());
}

std::vector<std::string> SplitWords(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'') {
      cur.push_back(static_cast<char>(std::tolower(u)));
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

Embedding WordVectors::Phrase(std::string_view phrase) const {
  Embedding e;
  Eigen::VectorXf sum = Eigen::VectorXf::Zero(dimensions());
  for (const auto& w : SplitWords(phrase)) {
    if (const auto v = Vector(w)) {
      sum += *v;
      e.known.push_back(w);
    } else {
      e.unknown.push_back(w);
    }
  }
  if (!e.known.empty() && sum.norm() > 1e-6f) e.vector = sum.normalized();
  return e;
}

std::vector<Neighbour> WordVectors::Nearest(const Eigen::VectorXf& v, int k, int max_rank,
                                            const std::vector<std::string>& exclude) const {
  if (v.size() != dimensions() || k <= 0) return {};
  const Eigen::VectorXf u = v.normalized();
  using Item = std::pair<float, int>;  // (similarity, index), a min-heap of the best k
  std::priority_queue<Item, std::vector<Item>, std::greater<>> best;
  const int d = dimensions();
  for (int i = 0; i < size(); ++i) {
    if (max_rank > 0 && m_->rank[i] >= static_cast<std::uint32_t>(max_rank)) continue;
    const float s = Eigen::Map<const Eigen::VectorXf>(m_->matrix + std::size_t(i) * d, d).dot(u);
    if (static_cast<int>(best.size()) == k && s <= best.top().first) continue;
    const std::string_view w = m_->word(i);
    if (std::find(exclude.begin(), exclude.end(), w) != exclude.end()) continue;
    best.emplace(s, i);
    if (static_cast<int>(best.size()) > k) best.pop();
  }
  std::vector<Neighbour> out;
  for (; !best.empty(); best.pop())
    out.push_back({std::string(m_->word(best.top().second)), best.top().first});
  std::reverse(out.begin(), out.end());
  return out;
}

std::optional<double> Similarity(const Embedding& a, const Embedding& b) {
  if (a.empty() || b.empty() || a.vector.size() != b.vector.size()) return std::nullopt;
  return static_cast<double>(a.vector.dot(b.vector));
}

}  // namespace seekbench::perception
