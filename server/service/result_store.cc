#include "server/service/result_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <utility>

namespace slopesph::service {
namespace {

const char* const kPartialSuffix = ".partial";

// The rename of a result directory must reach the disk before the job is marked successful.
void fsync_directory(const std::filesystem::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

ResultStore::ResultStore(std::filesystem::path root) : root_(std::move(root)) {}

std::filesystem::path ResultStore::partial_directory(const std::string& id) const {
  return root_ / (id + kPartialSuffix);
}

std::filesystem::path ResultStore::published_directory(const std::string& id) const {
  return root_ / id;
}

std::filesystem::path ResultStore::fresh_partial(const std::string& id) const {
  const std::filesystem::path partial = partial_directory(id);
  std::filesystem::remove_all(partial);
  std::filesystem::create_directories(partial);
  return partial;
}

std::filesystem::path ResultStore::resumable_partial(const std::string& id) const {
  const std::filesystem::path partial = partial_directory(id);
  std::filesystem::create_directories(partial);
  return partial;
}

void ResultStore::publish(const std::string& id) const {
  const std::filesystem::path published = published_directory(id);
  std::filesystem::remove_all(published);  // an earlier attempt's, never marked successful
  std::filesystem::rename(partial_directory(id), published);
  fsync_directory(root_);
}

void ResultStore::remove(const std::string& id) const {
  std::error_code ignored;
  std::filesystem::remove_all(published_directory(id), ignored);
  std::filesystem::remove_all(partial_directory(id), ignored);
}

std::filesystem::path ResultStore::file(const std::string& id, const std::string& name) const {
  return published_directory(id) / name;
}

void ResultStore::sweep(const JobPredicate& is_successful, const JobPredicate& is_queued) const {
  std::filesystem::create_directories(root_);
  for (const auto& entry : std::filesystem::directory_iterator(root_)) {
    const std::filesystem::path& path = entry.path();
    const bool partial = path.extension() == kPartialSuffix;
    const std::string id = (partial ? path.stem() : path.filename()).string();
    if (partial ? !is_queued(id) : !is_successful(id)) std::filesystem::remove_all(path);
  }
}

}  // namespace slopesph::service
