#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace seekbench {
namespace fs = std::filesystem;

std::string AtomicTempPath(const std::string& path) {
  const fs::path p(path);
  const std::string name = p.filename().string();
  // ".tmp" goes before the first extension, so that every extension is kept.
  const std::size_t dot = name.find('.', 1);
  const std::string temp =
      dot == std::string::npos ? name + ".tmp" : name.substr(0, dot) + ".tmp" + name.substr(dot);
  return (p.parent_path() / temp).string();
}

void SyncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // A folder on a file system that cannot sync folders says EINVAL: nothing more can be done.
  if (rc != 0 && err != EINVAL) {
    throw std::runtime_error("cannot sync " + path + ": " + std::strerror(err));
  }
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_(AtomicTempPath(path_)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::Commit() {
  if (committed_) return;
  if (!fs::is_regular_file(temp_)) throw std::runtime_error("cannot write " + path_);
  SyncPath(temp_);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  committed_ = true;
  const fs::path parent = fs::path(path_).parent_path();
  SyncPath(parent.empty() ? "." : parent.string());
}

void ReplaceFolder(const std::string& staging, const std::string& target) {
  std::error_code ec;
  const bool exchange = fs::exists(target, ec);
  const int rc =
      exchange ? ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE)
               : std::rename(staging.c_str(), target.c_str());
  if (rc != 0) {
    throw std::runtime_error("cannot move " + staging + " to " + target + ": " +
                             std::strerror(errno));
  }
  const fs::path parent = fs::absolute(target).parent_path();
  SyncPath(parent.string());
  if (exchange) fs::remove_all(staging);  // the old folder, now at the staging name
}

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  std::FILE* f = std::fopen(file.temp_path().c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !written) {
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(written ? errno : err));
  }
  file.Commit();
}

}  // namespace seekbench
