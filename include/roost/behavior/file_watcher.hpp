#pragma once
// Notices that a file was changed, replaced (new inode, as editors that save by rename do), created or
// removed by comparing stat() snapshots: one system call, cheap enough to call every cycle.

#include <cstdint>
#include <string>

namespace roost::behavior {

class FileWatcher {
 public:
  explicit FileWatcher(std::string path);

  // True when the file differs from the last snapshot (which this call then updates).
  bool changed();
  const std::string& path() const { return path_; }

 private:
  struct Snapshot {
    bool exists = false;
    std::int64_t mtimeNs = 0;
    std::int64_t ctimeNs = 0;
    std::int64_t size = 0;
    std::uint64_t inode = 0;
    std::uint64_t device = 0;
    bool operator==(const Snapshot&) const = default;
  };
  Snapshot take() const;

  std::string path_;
  Snapshot last_;
};

}  // namespace roost::behavior
