#include "icp/agent/blackboard/shm_segment.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <utility>

#include "icp/agent/blackboard/error.hpp"

namespace icp::agent::bb {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& name, int err) {
  const ErrorKind kind = err == ENOENT ? ErrorKind::kNotFound : ErrorKind::kSystem;
  throw BlackboardError(kind, "blackboard '" + name + "': " + what + ": " + std::strerror(err));
}

void* map(int fd, std::size_t size, const std::string& name) {
  void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) {
    const int err = errno;
    close(fd);
    fail("mmap", name, err);
  }
  close(fd);
  return p;
}

/// Why a segment is not to be trusted: another owner, or a mode that lets
/// others in. nullopt when only this user can read and write it.
std::optional<std::string> untrusted(const struct stat& st) {
  if (!S_ISREG(st.st_mode)) return "is not a regular shared-memory object";
  if (st.st_uid != geteuid()) {
    return "is owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " +
           std::to_string(geteuid()) + ")";
  }
  if ((st.st_mode & 0077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return std::string("has mode ") + mode + " (group or others may use it; a blackboard is 0600)";
  }
  return std::nullopt;
}

}  // namespace

ShmSegment ShmSegment::create(const std::string& name, std::size_t size, bool& existed) {
  existed = false;
  const int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    if (errno == EEXIST) {
      existed = true;
      return ShmSegment();
    }
    fail("shm_open (create)", name, errno);
  }
  if (fchmod(fd, 0600) != 0 || ftruncate(fd, static_cast<off_t>(size)) != 0) {
    const int err = errno;
    close(fd);
    shm_unlink(name.c_str());
    fail("ftruncate", name, err);
  }
  ShmSegment seg;
  seg.name_ = name;
  seg.size_ = size;
  seg.data_ = map(fd, size, name);
  return seg;
}

ShmSegment ShmSegment::open(const std::string& name) {
  const int fd = shm_open(name.c_str(), O_RDWR, 0600);
  if (fd < 0) {
    if (errno == ENOENT)
      throw BlackboardError(ErrorKind::kNotFound,
                            "no blackboard '" + name + "' (is the basic agent running?)");
    fail("shm_open", name, errno);
  }
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int err = errno;
    close(fd);
    fail("fstat", name, err);
  }
  if (auto why = untrusted(st)) {
    close(fd);
    throw BlackboardError(ErrorKind::kUntrusted,
                          "blackboard '" + name + "' " + *why +
                              ": refusing it (whoever can write it can command the body); "
                              "use another name, or have its owner remove it (scripts/shm_clean "
                              "--remove removes a stale one of this user)");
  }
  ShmSegment seg;
  seg.name_ = name;
  seg.size_ = static_cast<std::size_t>(st.st_size);
  if (seg.size_ == 0) {
    close(fd);
    throw BlackboardError(ErrorKind::kNotReady, "blackboard '" + name + "' is still being created");
  }
  seg.data_ = map(fd, seg.size_, name);
  return seg;
}

ShmSegment::ShmSegment(ShmSegment&& other) noexcept
    : name_(std::move(other.name_)),
      data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)) {}

ShmSegment& ShmSegment::operator=(ShmSegment&& other) noexcept {
  if (this != &other) {
    reset();
    name_ = std::move(other.name_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

ShmSegment::~ShmSegment() { reset(); }

void ShmSegment::reset() {
  if (data_ != nullptr) munmap(data_, size_);
  data_ = nullptr;
  size_ = 0;
}

void ShmSegment::unlink() {
  if (!name_.empty()) shm_unlink(name_.c_str());
}

}  // namespace icp::agent::bb
