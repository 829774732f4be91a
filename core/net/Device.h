#pragma once
// Choosing where the network runs and how many threads it uses.

#include "util/Status.h"

#include <torch/torch.h>

#include <string>

namespace ib {

// "auto" (CUDA when this LibTorch has it and a GPU is present), "cpu", "cuda".
Result<torch::Device> resolveDevice(const std::string &name);

// Physical cores (not hyper-threads) of this machine.
int physicalCoreCount();

// Sets LibTorch's intra-op thread count, and OpenCV's, for the whole
// process; 0 = physical cores. The first call also installs the cache of
// large CPU buffers (net/CpuMemory.h), so every program that computes goes
// through here.
// Oversubscribing (more threads than free cores) slows training by an order
// of magnitude on small machines, so this is the single place that decides.
void configureThreads(int threads);

} // namespace ib
