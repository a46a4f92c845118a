#include "roost/behavior/file_watcher.hpp"

#include <sys/stat.h>

namespace roost::behavior {

FileWatcher::FileWatcher(std::string path) : path_(std::move(path)), last_(take()) {}

FileWatcher::Snapshot FileWatcher::take() const {
  Snapshot s;
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) return s;
  s.exists = true;
  s.mtimeNs = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  s.ctimeNs = static_cast<std::int64_t>(st.st_ctim.tv_sec) * 1000000000 + st.st_ctim.tv_nsec;
  s.size = static_cast<std::int64_t>(st.st_size);
  s.inode = static_cast<std::uint64_t>(st.st_ino);
  s.device = static_cast<std::uint64_t>(st.st_dev);
  return s;
}

bool FileWatcher::changed() {
  const Snapshot now = take();
  if (now == last_) return false;
  last_ = now;
  return true;
}

}  // namespace roost::behavior
