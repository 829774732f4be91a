#include "net/Device.h"
#include "net/CpuMemory.h"
#include "util/SideBySide.h"

#include <opencv2/core.hpp>

#include <QCoreApplication>

#include <fstream>
#include <set>
#include <thread>

namespace ib {

namespace {
struct DeviceText {
    Q_DECLARE_TR_FUNCTIONS(Device)
};
} // namespace

Result<torch::Device> resolveDevice(const std::string &name)
{
    if (name == "cpu")
        return torch::Device(torch::kCPU);
    if (name == "cuda") {
        if (!torch::cuda::is_available())
            return Status::usage(DeviceText::tr("--device cuda: this LibTorch build has no CUDA support or no GPU is present").toStdString());
        return torch::Device(torch::kCUDA);
    }
    if (name == "auto" || name.empty())
        return torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
    return Status::usage(DeviceText::tr("Unknown device '%1' (use auto, cpu or cuda)").arg(QString::fromStdString(name)).toStdString());
}

int physicalCoreCount()
{
    std::ifstream in("/proc/cpuinfo");
    std::set<std::pair<int, int>> cores;
    std::string line;
    int physical = 0;
    while (std::getline(in, line)) {
        if (line.rfind("physical id", 0) == 0)
            physical = std::atoi(line.substr(line.find(':') + 1).c_str());
        else if (line.rfind("core id", 0) == 0)
            cores.insert({physical, std::atoi(line.substr(line.find(':') + 1).c_str())});
    }
    const int logical = int(std::max(1u, std::thread::hardware_concurrency()));
    if (cores.empty())
        return logical;
    return std::max(1, std::min(logical, int(cores.size())));
}

void configureThreads(int threads)
{
    static bool configured = false;
    const int n = threads > 0 ? threads : physicalCoreCount();
    torch::set_num_threads(n);
    // OpenCV's pool (flow, resizing, decoding) gets the same budget, not one
    // thread per logical CPU of its own next to LibTorch's.
    cv::setNumThreads(n);
    // Work that core runs side by side itself (both directions' flows).
    setSideBySideThreads(n);
    if (!configured) {
        installCpuMemoryCache();
        // Inter-op parallelism is only settable once, before any parallel work.
        try {
            torch::set_num_interop_threads(1);
        } catch (...) {
        }
        configured = true;
    }
}

} // namespace ib
