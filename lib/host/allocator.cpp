#include "host/allocator.hpp"

#include <malloc.h>

namespace forehand::host {

void tune_allocator() {
  mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TOP_PAD, 16 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
}

}  // namespace forehand::host
