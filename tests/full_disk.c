/* a disk that fills up, for tests (LD_PRELOAD): writes to files under $BRIO_TEST_FULL_DIR get $BRIO_TEST_FULL_BYTES
   bytes in all (default 0), then fail with ENOSPC, as a full disk's do; every other write passes through */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long long bytes_left = -1; /* -1: not read from the environment yet */

/* whether a write of n bytes to fd finds the disk full (and, if not, the bytes taken from what is left) */
static int disk_full(int fd, size_t n) {
  const char* dir = getenv("BRIO_TEST_FULL_DIR");
  if (!dir || !*dir) return 0;
  char link[64], target[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t len = readlink(link, target, sizeof target - 1);
  if (len < 0) return 0;
  target[len] = '\0';
  if (strncmp(target, dir, strlen(dir)) != 0) return 0;
  long long left = __atomic_load_n(&bytes_left, __ATOMIC_SEQ_CST);
  if (left < 0) {
    const char* given = getenv("BRIO_TEST_FULL_BYTES");
    long long start = given ? atoll(given) : 0;
    long long unset = -1;
    __atomic_compare_exchange_n(&bytes_left, &unset, start, 0, __ATOMIC_SEQ_CST, __ATOMIC_SEQ_CST);
  }
  for (;;) {
    left = __atomic_load_n(&bytes_left, __ATOMIC_SEQ_CST);
    if ((long long)n > left) return 1;
    if (__atomic_compare_exchange_n(&bytes_left, &left, left - (long long)n, 0, __ATOMIC_SEQ_CST, __ATOMIC_SEQ_CST))
      return 0;
  }
}

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  if (n > 0 && disk_full(fd, n)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
  static ssize_t (*real)(int, const struct iovec*, int);
  if (!real) real = (ssize_t(*)(int, const struct iovec*, int))dlsym(RTLD_NEXT, "writev");
  size_t n = 0;
  for (int i = 0; i < count; ++i) n += iov[i].iov_len;
  if (n > 0 && disk_full(fd, n)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, iov, count);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t at) {
  static ssize_t (*real)(int, const void*, size_t, off_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  if (n > 0 && disk_full(fd, n)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n, at);
}

/* off_t is 64 bits here: pwrite64 is pwrite */
ssize_t pwrite64(int fd, const void* buf, size_t n, off_t at) { return pwrite(fd, buf, n, at); }
