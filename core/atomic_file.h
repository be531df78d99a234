#pragma once
/// Files written whole or not at all. Whatever kills the process (SIGKILL, a full disk, a power
/// cut once the rename is on disk), the target holds either its old bytes or all the new ones.

#include <string>
#include <string_view>

namespace seekbench {

/// One file written atomically: the writer fills temp_path(), a name beside the target with the
/// same extensions (report.tmp.md for report.md, model.tmp.yml.gz for model.yml.gz), so that
/// writers which pick the format by extension (cv::imwrite, cv::FileStorage, gnuplot, encoders)
/// write the right one. Commit() fsyncs it, renames it over the target and fsyncs the folder;
/// an AtomicFile destroyed uncommitted removes its temporary file. The folder must exist.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

  /// Throws std::runtime_error (naming the target) if the temporary file is missing or cannot be
  /// synced or renamed; the target is then untouched.
  void Commit();

 private:
  std::string path_;
  std::string temp_;
  bool committed_{false};
};

/// `bytes` to `path` through an AtomicFile.
void WriteFileAtomically(const std::string& path, std::string_view bytes);

/// The temporary name AtomicFile uses for `path`.
std::string AtomicTempPath(const std::string& path);

/// Puts the folder `staging` at `target` in one step: exchanged with the old `target` where there
/// is one (renameat2's RENAME_EXCHANGE; the old folder is then removed), renamed otherwise.
/// Whoever looks at `target` sees the whole old folder or the whole new one. Both must lie on one
/// file system. Throws std::runtime_error naming them on failure, `target` untouched.
void ReplaceFolder(const std::string& staging, const std::string& target);

/// fsync of a file or folder that exists; throws std::runtime_error naming it on failure.
void SyncPath(const std::string& path);

}  // namespace seekbench
