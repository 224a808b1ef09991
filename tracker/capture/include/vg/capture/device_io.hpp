#pragma once
// The few system calls V4L2 capture needs, behind one small interface so the capture code can
// run against a fake device in tests (these machines have no camera). Every function follows
// the syscall's own convention: -1 (or MAP_FAILED) on failure with errno set.
#include <sys/types.h>

#include <cstddef>
#include <memory>
#include <string>

namespace vg::capture {

class DeviceIo {
 public:
  virtual ~DeviceIo() = default;
  virtual int open(const std::string& path, int flags) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) = 0;
  virtual int munmap(void* addr, std::size_t length) = 0;
  // poll(2) for POLLIN on one descriptor: > 0 ready, 0 timed out, -1 error.
  virtual int poll(int fd, int timeout_ms) = 0;
};

// The real thing: ::open, ::ioctl (retried on EINTR), ::mmap, ::poll.
std::shared_ptr<DeviceIo> system_device_io();

}  // namespace vg::capture
