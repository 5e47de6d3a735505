// Keeps memory that a CPU Vulkan driver frees every frame inside the process.
//
// llvmpipe (lavapipe) mallocs its bins and tile data for every frame and frees them when
// the frame is done. With glibc's default settings the freed top of the heap is handed
// back to the kernel (trim threshold and top pad of 128 KiB) and faulted back in, page by
// page, on the next frame: on Venus at 1280x720 that made the scene pass 3 to 4 times
// slower than the drawing itself (perf: the time is in the kernel's page-fault handler).
// The Context calls this once it has picked a CPU device; a GPU driver does its work in
// memory the kernel does not take back, so it is left alone there.
#pragma once

namespace celvk {

// Raises glibc's trim threshold, top pad and mmap threshold for the whole process
// (mallopt), once. Returns false where it cannot (another C library). Process-wide by
// nature: the cost is that resident memory stays at its peak until malloc_trim().
bool keepFreedMemoryInProcess();

}  // namespace celvk
