#pragma once

namespace forehand::host {

/// Keeps glibc from returning heap memory to the kernel after every free. The helm builds
/// objective grids of ~75 KiB each iteration; with glibc's default 128 KiB trim threshold each
/// free shrinks the heap with brk and the next iteration grows it again, and on this VM every
/// such round trip costs a TLB flush: measured 534 us per helm decision, >90% in the kernel.
/// Call once at the start of main().
void tune_allocator();

}  // namespace forehand::host
