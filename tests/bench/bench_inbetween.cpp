// bench-inbetween: how close training and generation come to what this
// machine can do (issue 4, docs/benchmarks.md).
//
// In one run it measures
//   1. the machine's peak for this work: 3×3 convolutions of this LibTorch
//      build at the channel counts of the network's layer table, fp32 and
//      bf16 (autocast through PrecisionScope, as the network runs, and
//      native bf16 tensors);
//   2. training (runTraining, the code the app uses) for the quick preset
//      and the paper's scan preset: samples/s and GFLOP/s per step;
//   3. generation (NetworkInterpolator, tiled) of a 1754×1240 frame at
//      width 1 and at the quick preset's width, and the peak resident memory
//      of each configuration in its own child process (also a 3508×2480
//      frame at width 1);
//   4. the FLOP counts used, from the layer table, checked against the
//      network's own modules;
//   5. with --busy, training again while another process keeps one core busy;
//   6. data preparation time per batch against the step time.
//
// FLOP convention: 1 multiply-add = 2 FLOPs; convolutions only (bias, ReLU,
// upsampling, concatenation and the loss are not counted); a training step
// counts 3× the forward pass (forward, gradient of the input, gradient of
// the weights).

#include "generation/MotionInterpolator.h"
#include "generation/NetworkInterpolator.h"
#include "io/Cut.h"
#include "net/CpuMemory.h"
#include "net/Device.h"
#include "net/InbetweenNet.h"
#include "net/LayerTable.h"
#include "net/TensorImage.h"
#include "synthetic/SyntheticAnimation.h"
#include "training/Augmentation.h"
#include "training/Precision.h"
#include "training/Trainer.h"
#include "training/TrainingSettings.h"
#include "util/SideBySide.h"

#include <ATen/Parallel.h>
#include <ATen/Version.h>
#include <torch/cuda.h>
#include <torch/torch.h>
#include <torch/version.h>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace ib;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---------------------------------------------------------------- options

struct Options {
    bool quick = false;
    bool busy = false;
    int threads = 0; // 0 = physical cores
    std::string json;
    std::string device = "auto";
    std::string cut;  // optional real cut for training and data preparation
    int scanBatch = 1;
    int repeats = 0;          // 0 = 3 (quick: 2)
    double seconds = 0;       // per peak measurement; 0 = 1 s (quick: 0.1 s)
    std::set<std::string> only; // empty = every section
    // Hidden: one generation measurement in this process (run by the parent).
    bool child = false;
    std::map<std::string, std::string> childArgs;
};

const std::set<std::string> kSections = {"flops", "peak", "train", "generate", "data", "motion"};

void printUsage(FILE *to)
{
    std::fprintf(to,
        "usage: bench-inbetween [--quick] [--busy] [--threads N] [--json FILE] [--only LIST]\n"
        "                       [--device auto|cpu|cuda] [--cut DIR] [--scan-batch N]\n"
        "                       [--repeats N] [--seconds S]\n"
        "  --quick        short measurements at reduced sizes (smoke check, < 2 min)\n"
        "  --busy         also measure training while a child process spins on one core\n"
        "  --threads N    intra-op threads (default: physical cores, via configureThreads)\n"
        "  --json FILE    also write every figure to FILE\n"
        "  --only LIST    comma-separated sections: flops,peak,train,generate,data,motion\n"
        "  --device D     where the network runs (default auto: CUDA when available)\n"
        "  --cut DIR      train and prepare data from this cut (default: a synthetic cut)\n"
        "  --scan-batch N batch of the scan preset measurement (default 1; the paper used 13)\n"
        "  --repeats N    repeats per measurement, best reported (default 3, quick 2)\n"
        "  --seconds S    length of one peak measurement (default 1, quick 0.1)\n");
}

bool parseOptions(int argc, char **argv, Options *o, std::string *error)
{
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](std::string *out) {
            if (i + 1 >= argc) {
                *error = a + " needs a value";
                return false;
            }
            *out = argv[++i];
            return true;
        };
        std::string v;
        if (a == "--quick") {
            o->quick = true;
        } else if (a == "--busy") {
            o->busy = true;
        } else if (a == "--threads" || a == "--scan-batch" || a == "--repeats") {
            if (!value(&v))
                return false;
            char *end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            if (!end || *end || n < (a == "--threads" ? 0 : 1) || n > 4096) {
                *error = a + ": not a valid count: " + v;
                return false;
            }
            (a == "--threads" ? o->threads : a == "--scan-batch" ? o->scanBatch : o->repeats) = int(n);
        } else if (a == "--seconds") {
            if (!value(&v))
                return false;
            char *end = nullptr;
            o->seconds = std::strtod(v.c_str(), &end);
            if (!end || *end || !(o->seconds > 0) || o->seconds > 600) {
                *error = "--seconds: not a valid duration: " + v;
                return false;
            }
        } else if (a == "--json") {
            if (!value(&o->json))
                return false;
        } else if (a == "--device") {
            if (!value(&o->device))
                return false;
        } else if (a == "--cut") {
            if (!value(&o->cut))
                return false;
        } else if (a == "--only") {
            if (!value(&v))
                return false;
            std::stringstream ss(v);
            std::string item;
            while (std::getline(ss, item, ',')) {
                if (item.empty())
                    continue;
                if (item == "busy") { // training with and without a busy core
                    o->busy = true;
                    item = "train";
                }
                if (!kSections.count(item)) {
                    *error = "--only: unknown section '" + item + "' (flops, peak, train, generate, data, motion, busy)";
                    return false;
                }
                o->only.insert(item);
            }
        } else if (a == "--child-generate") {
            o->child = true;
        } else if (o->child && a.find('=') != std::string::npos) {
            o->childArgs[a.substr(0, a.find('='))] = a.substr(a.find('=') + 1);
        } else if (a == "--help" || a == "-h") {
            printUsage(stdout);
            std::exit(0);
        } else {
            *error = "unknown option " + a;
            return false;
        }
    }
    return true;
}

// ---------------------------------------------------------------- helpers

QString qs(const std::string &s) { return QString::fromStdString(s); }
QString qs(const char *s) { return QString::fromUtf8(s); }

void sync(const torch::Device &device)
{
    if (device.is_cuda())
        torch::cuda::synchronize();
}

// VmHWM / VmRSS of this process in KiB (Linux), -1 when unknown.
long procStatusKiB(const char *field)
{
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::string key = std::string(field) + ":";
    while (std::getline(in, line)) {
        if (line.rfind(key, 0) == 0)
            return std::atol(line.c_str() + key.size());
    }
    return -1;
}

std::string cpuModel()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            std::string m = line.substr(line.find(':') + 1);
            m.erase(0, m.find_first_not_of(' '));
            return m;
        }
    }
    return "unknown";
}

std::vector<std::string> cpuFlagsOfInterest()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    std::set<std::string> flags;
    while (std::getline(in, line)) {
        if (line.rfind("flags", 0) == 0) {
            std::stringstream ss(line.substr(line.find(':') + 1));
            std::string f;
            while (ss >> f)
                flags.insert(f);
            break;
        }
    }
    std::vector<std::string> out;
    for (const char *f : {"avx2", "fma", "avx512f", "avx512_vnni", "avx512_bf16", "amx_tile", "amx_bf16", "amx_int8"})
        if (flags.count(f))
            out.push_back(f);
    return out;
}

// The lines of LibTorch's build configuration that say which kernels run.
std::vector<std::string> torchConfigLines()
{
    std::vector<std::string> out;
    std::stringstream ss(at::show_config());
    std::string line;
    while (std::getline(ss, line)) {
        line.erase(0, line.find_first_not_of(" -"));
        if (line.rfind("Build settings:", 0) == 0) {
            // One long line of KEY=VALUE, ...: keep the ones about kernels.
            std::stringstream items(line.substr(15));
            std::string item, kept;
            while (std::getline(items, item, ',')) {
                item.erase(0, item.find_first_not_of(' '));
                for (const char *key : {"BLAS_INFO=", "LAPACK_INFO=", "USE_MKLDNN=", "USE_OPENMP=", "USE_CUDA=", "USE_CUDNN="})
                    if (item.rfind(key, 0) == 0)
                        kept += (kept.empty() ? "" : ", ") + item;
            }
            out.push_back("Build settings: " + kept);
            continue;
        }
        for (const char *key : {"CPU capability", "MKL", "OpenMP", "CUDA", "cuDNN"}) {
            if (line.find(key) != std::string::npos) {
                out.push_back(line);
                break;
            }
        }
    }
    return out;
}

// The BLAS, oneDNN and OpenMP libraries this process actually mapped (so a
// reference BLAS behind a "generic" BLAS_INFO shows up by name).
std::vector<std::string> mappedComputeLibraries()
{
    std::ifstream in("/proc/self/maps");
    std::string line;
    std::set<std::string> libs;
    while (std::getline(in, line)) {
        const size_t slash = line.find('/');
        if (slash == std::string::npos)
            continue;
        const std::string path = line.substr(slash);
        const std::string name = path.substr(path.rfind('/') + 1);
        for (const char *key : {"blas", "lapack", "mkl", "dnnl", "gomp", "iomp", "omp.so", "cudnn", "cublas"}) {
            if (name.find(key) != std::string::npos) {
                libs.insert(path);
                break;
            }
        }
    }
    return {libs.begin(), libs.end()};
}

std::string shapeLabel(double width) { char b[32]; std::snprintf(b, sizeof b, "width %g", width); return b; }

// ------------------------------------------------------------- FLOP counts

struct LayerCost {
    int layer = 0;
    const char *stream = "high";
    int in = 0, out = 0, stride = 1;
    int outDivisor = 1;        // output size = full size / outDivisor
    double macsPerPixel = 0;   // per full-resolution pixel
};

// Every convolution of the network, from the paper's table (the same walk as
// InbetweenNetImpl's constructor and multiplyAddsPerPixel).
std::vector<LayerCost> layerCosts(const NetworkShape &s)
{
    const auto &t = paperLayerTable();
    std::vector<LayerCost> out;
    for (int l = 0; l <= kLastHighLayer; ++l) {
        const int div = t[size_t(l)].sizeDivisor * t[size_t(l)].stride;
        const double pixels = 1.0 / (double(div) * div);
        LayerCost h;
        h.layer = l;
        h.stream = "high";
        h.in = s.highChannels(l) + ((l >= kFirstCrossLayer && l <= kLastCrossLayer) ? s.lowChannels(l) : 0);
        h.out = s.highChannels(l + 1);
        h.stride = t[size_t(l)].stride;
        h.outDivisor = div;
        h.macsPerPixel = pixels * 9.0 * h.in * h.out;
        out.push_back(h);
        if (l >= kFirstLowLayer && l <= kLastLowLayer) {
            LayerCost lo = h;
            lo.stream = "low";
            lo.in = s.lowChannels(l);
            lo.out = s.lowChannels(l + 1);
            lo.macsPerPixel = pixels * 9.0 * lo.in * lo.out;
            out.push_back(lo);
        }
    }
    return out;
}

// Checks the table-derived layers against the network's own modules and
// against multiplyAddsPerPixel. Returns an empty string when all agree.
std::string checkAgainstNetwork(const NetworkShape &shape, const std::vector<LayerCost> &layers)
{
    NetworkConfig config;
    config.shape = shape;
    InbetweenNet net(config);
    const auto params = net->named_parameters();
    std::ostringstream problems;
    size_t convs = 0;
    for (const auto &p : params) {
        if (p.key().size() > 7 && p.key().compare(p.key().size() - 7, 7, ".weight") == 0)
            ++convs;
    }
    if (convs != layers.size())
        problems << "network has " << convs << " convolutions, table " << layers.size() << "; ";
    double sum = 0;
    for (const LayerCost &c : layers) {
        sum += c.macsPerPixel;
        const std::string key = std::string(c.stream) + std::to_string(c.layer) + ".weight";
        const torch::Tensor *w = params.find(key);
        if (!w) {
            problems << key << " missing; ";
            continue;
        }
        if (w->size(0) != c.out || w->size(1) != c.in || w->size(2) != 3 || w->size(3) != 3)
            problems << key << " is " << w->sizes() << ", table says " << c.out << "x" << c.in << "x3x3; ";
    }
    const double reference = multiplyAddsPerPixel(shape);
    if (std::abs(sum - reference) > 1e-9 * reference)
        problems << "sum " << sum << " != multiplyAddsPerPixel " << reference << "; ";
    return problems.str();
}

// Pixels the tiled generator runs the network on (tiles overlap by their
// margins): the same windows as NetworkInterpolator::runTiled.
double tiledPixels(int width, int height, TilingSettings tiling)
{
    const int W = (width + kSizeMultiple - 1) / kSizeMultiple * kSizeMultiple;
    const int H = (height + kSizeMultiple - 1) / kSizeMultiple * kSizeMultiple;
    const int T = std::max(16, tiling.tileSize / 16 * 16), M = std::max(0, tiling.margin / 16 * 16);
    if (W <= T + 2 * M && H <= T + 2 * M)
        return double(W) * H;
    double pixels = 0;
    for (int y0 = 0; y0 < H; y0 += T) {
        for (int x0 = 0; x0 < W; x0 += T) {
            const int ix0 = std::max(0, x0 - M), iy0 = std::max(0, y0 - M);
            const int ix1 = std::min(W, x0 + T + M), iy1 = std::min(H, y0 + T + M);
            pixels += double(ix1 - ix0) * (iy1 - iy0);
        }
    }
    return pixels;
}

double paddedPixels(int width, int height)
{
    const int W = (width + kSizeMultiple - 1) / kSizeMultiple * kSizeMultiple;
    const int H = (height + kSizeMultiple - 1) / kSizeMultiple * kSizeMultiple;
    return double(W) * H;
}

double forwardFlopsPerPixel(const NetworkShape &s) { return 2.0 * multiplyAddsPerPixel(s); }

// ----------------------------------------------------------- busy machine

// A child process spinning on one core until killed (it also dies with us).
class Spinner {
public:
    Spinner()
    {
        const pid_t parent = getpid();
        m_pid = fork();
        if (m_pid == 0) {
            prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (getppid() != parent)
                _exit(0);
            volatile unsigned long counter = 0;
            for (;;)
                counter = counter + 1;
        }
    }
    ~Spinner()
    {
        if (m_pid > 0) {
            kill(m_pid, SIGKILL);
            int status = 0;
            waitpid(m_pid, &status, 0);
        }
    }
    bool ok() const { return m_pid > 0; }
    Spinner(const Spinner &) = delete;
    Spinner &operator=(const Spinner &) = delete;

private:
    pid_t m_pid = -1;
};

// ------------------------------------------------------------------ peak

struct PeakPoint {
    int channels = 0;
    int batch = 1, height = 0, width = 0;
    // GFLOP/s, best of the repeats; *Nhwc: the input in channels-last
    // layout, as the network runs on the CPU (InbetweenNet::forward)
    double fp32 = 0, fp32Nhwc = 0, bf16Autocast = 0, bf16AutocastNhwc = 0, bf16Native = 0;
};

struct Peak {
    std::vector<PeakPoint> points;
    double fp32 = 0, bf16 = 0;
    int fp32Channels = 0, bf16Channels = 0;
    const char *fp32Path = "none";
    const char *bf16Path = "none";
    bool measured = false;
};

enum class ConvVariant { Float32, BFloat16Autocast, BFloat16Native };

// GFLOP/s of one c→c 3×3 stride-1 convolution, best of `repeats`
// measurements of about `seconds` each, after a warm-up.
double measureConv(int c, int batch, int h, int w, ConvVariant variant, bool channelsLast, const torch::Device &device,
                   double seconds, int repeats)
{
    torch::manual_seed(1);
    torch::nn::Conv2d conv(torch::nn::Conv2dOptions(c, c, 3).stride(1).padding(1).bias(true));
    conv->to(device);
    const bool bf16 = variant != ConvVariant::Float32;
    if (variant == ConvVariant::BFloat16Native)
        conv->to(torch::kBFloat16);
    // Inputs as the network's hidden layers see them: bf16 activations
    // under autocast (the first layer's cast aside), fp32 otherwise.
    torch::Tensor x = torch::rand({batch, c, h, w}, torch::TensorOptions().device(device)).to(bf16 ? torch::kBFloat16 : torch::kFloat32);
    if (channelsLast)
        x = x.contiguous(torch::MemoryFormat::ChannelsLast);
    torch::InferenceMode inference;
    std::optional<PrecisionScope> scope;
    if (variant == ConvVariant::BFloat16Autocast)
        scope.emplace(Precision::BFloat16, device);
    const double flopsPerCall = 2.0 * 9.0 * c * c * double(h) * w * batch;

    auto runCalls = [&](int n) {
        sync(device);
        const auto t0 = Clock::now();
        for (int i = 0; i < n; ++i) {
            torch::Tensor y = conv->forward(x);
            (void)y;
        }
        sync(device);
        return secondsSince(t0);
    };
    // Warm-up: at least two calls and a fifth of a measurement.
    double perCall = 0;
    {
        runCalls(1);
        const auto t0 = Clock::now();
        int n = 0;
        do {
            perCall = runCalls(1);
            ++n;
        } while (n < 2 || secondsSince(t0) < 0.2 * seconds);
        perCall = secondsSince(t0) / n;
    }
    const int calls = std::max(1, int(std::lround(seconds / std::max(perCall, 1e-9))));
    double best = 0;
    for (int r = 0; r < repeats; ++r)
        best = std::max(best, calls * flopsPerCall / runCalls(calls) / 1e9);
    return best;
}

// The hidden channel counts of the width-1 network and the largest spatial
// size (smallest divisor of the reference crop) each occurs at.
std::map<int, int> tableChannelCounts()
{
    NetworkShape s; // width 1
    const auto &t = paperLayerTable();
    std::map<int, int> divisorOf;
    auto note = [&](int c, int div) {
        if (c <= 0)
            return;
        auto it = divisorOf.find(c);
        if (it == divisorOf.end() || div < it->second)
            divisorOf[c] = div;
    };
    for (int r = 1; r <= kLastHighLayer; ++r)
        note(s.highChannels(r), t[size_t(r)].sizeDivisor);
    for (int r = kFirstLowLayer + 1; r <= kLastLowLayer; ++r)
        note(s.lowChannels(r), t[size_t(r)].sizeDivisor);
    return divisorOf;
}

Peak measurePeak(const Options &o, const torch::Device &device, double seconds, int repeats)
{
    Peak peak;
    peak.measured = true;
    // Size: where the channel count occurs in the scan preset's 1024×512
    // crop; small layers are batched up to about 1 GFLOP a call (quick: 0.1,
    // and a 256×128 crop: on a CPU without native bf16 one full-size bf16
    // call takes about a second, and the smoke check must stay short).
    const double target = o.quick ? 2e8 : 2e9;
    const int cropDivisor = o.quick ? 4 : 1;
    const auto counts = tableChannelCounts();
    std::printf("\n== 1. Machine peak: 3x3 convolution c->c, stride 1, padding 1 (GFLOP/s, best of %d x %.2g s) ==\n",
                repeats, seconds);
    std::printf("   channels from the layer table at width 1; size = where they occur in a %dx%d crop\n", 1024 / cropDivisor,
                512 / cropDivisor);
    std::printf("   bf16 autocast: fp32 weights, bf16 input, PrecisionScope (the network's path);\n");
    std::printf("   bf16 native: weights and input as at::kBFloat16 tensors, no autocast\n");
    std::printf("   NHWC: the input in channels-last layout (as the network runs on the CPU), else NCHW\n");
    std::printf("   %8s %16s %8s %10s %14s %11s %12s\n", "channels", "batch x HxW", "fp32", "fp32 NHWC", "bf16 autocast",
                "bf16 NHWC", "bf16 native");
    for (const auto &entry : counts) {
        const int c = entry.first, div = entry.second; // named, not bound: lambdas below capture them
        PeakPoint p;
        p.channels = c;
        p.height = std::max(16, 512 / cropDivisor / div);
        p.width = std::max(16, 1024 / cropDivisor / div);
        auto flops = [&] { return 2.0 * 9.0 * c * c * double(p.height) * p.width * p.batch; };
        while (flops() < target / 2 && p.batch < 64)
            p.batch *= 2;
        auto conv = [&](ConvVariant v, bool nhwc) { return measureConv(c, p.batch, p.height, p.width, v, nhwc, device, seconds, repeats); };
        p.fp32 = conv(ConvVariant::Float32, false);
        p.fp32Nhwc = conv(ConvVariant::Float32, true);
        p.bf16Autocast = conv(ConvVariant::BFloat16Autocast, false);
        p.bf16AutocastNhwc = conv(ConvVariant::BFloat16Autocast, true);
        p.bf16Native = conv(ConvVariant::BFloat16Native, false);
        char dims[48];
        std::snprintf(dims, sizeof dims, "%d x %dx%d", p.batch, p.height, p.width);
        std::printf("   %8d %16s %8.1f %10.1f %14.1f %11.1f %12.1f\n", c, dims, p.fp32, p.fp32Nhwc, p.bf16Autocast,
                    p.bf16AutocastNhwc, p.bf16Native);
        std::fflush(stdout);
        // The peak is the best this machine does, in whichever layout.
        const double f = std::max(p.fp32, p.fp32Nhwc);
        if (f > peak.fp32) {
            peak.fp32 = f;
            peak.fp32Channels = c;
            peak.fp32Path = p.fp32 >= p.fp32Nhwc ? "NCHW" : "NHWC";
        }
        const double b = std::max({p.bf16Autocast, p.bf16AutocastNhwc, p.bf16Native});
        if (b > peak.bf16) {
            peak.bf16 = b;
            peak.bf16Channels = c;
            peak.bf16Path = b == p.bf16Native ? "native" : b == p.bf16Autocast ? "autocast" : "autocast NHWC";
        }
        peak.points.push_back(p);
    }
    std::printf("   peak fp32: %.1f GFLOP/s (%d channels, %s); peak bf16: %.1f GFLOP/s (%d channels, %s); bf16/fp32 %.2fx\n",
                peak.fp32, peak.fp32Channels, peak.fp32Path, peak.bf16, peak.bf16Channels, peak.bf16Path,
                peak.fp32 > 0 ? peak.bf16 / peak.fp32 : 0.0);
    return peak;
}

double peakFor(const Peak &p, Precision precision) { return precision == Precision::Float32 ? p.fp32 : p.bf16; }

// --------------------------------------------------------------- training

struct TrainResult {
    std::string preset;
    Precision precision = Precision::Float32;
    bool busy = false;
    bool adaptiveThreads = false;
    int batch = 0, cropWidth = 0, cropHeight = 0;
    int steps = 0;              // timed steps (after the warm-up)
    double stepSeconds = 0;
    double samplesPerSecond = 0;
    double gflopPerStep = 0;    // 3 × forward
    double gflops = 0;
    std::string error;
};

int roundUp16(int v) { return (v + 15) / 16 * 16; }

// Steps of runTraining (prefetcher, autocast, loss, Adam: the app's code)
// timed from its progress reports, after `warmup` steps and at least
// `warmupSeconds` (time for the thread tuner to settle when `adaptive`).
// Without `adaptive` the thread count stays the configured one, so the
// figures are the machine's and comparable with the peak.
TrainResult measureTraining(const std::string &preset, Precision precision, int batch, cv::Size crop,
                            const std::shared_ptr<const std::vector<cv::Mat>> &drawings, const torch::Device &device,
                            int warmup, int minSteps, double seconds, bool busy, bool adaptive = false,
                            double warmupSeconds = 0)
{
    TrainResult r;
    r.preset = preset;
    r.precision = precision;
    r.busy = busy;
    r.adaptiveThreads = adaptive;
    TrainingSettings settings = *presetSettings(preset);
    settings.precision = precision;
    settings.batchSize = batch;
    settings.cropWidth = crop.width;
    settings.cropHeight = crop.height;
    settings.checkpointIntervalSeconds = 1e9;
    const cv::Size image = drawings->front().size();
    r.batch = batch;
    r.cropWidth = std::min(roundUp16(crop.width), roundUp16(image.width)); // as runTraining crops
    r.cropHeight = std::min(roundUp16(crop.height), roundUp16(image.height));
    r.gflopPerStep = 3.0 * forwardFlopsPerPixel(settings.network.shape) * r.cropWidth * r.cropHeight * batch / 1e9;

    TrainingRequest request;
    request.drawings = drawings;
    request.settings = settings;
    request.device = device;
    request.adaptiveThreads = adaptive;
    TrainingControl control;
    int64_t startIteration = -1, lastIteration = -1;
    double startSeconds = 0, lastSeconds = 0;
    bool done = false;
    TrainingCallbacks callbacks;
    callbacks.onProgress = [&](const TrainingProgress &p) {
        if (done || p.iteration < warmup || p.elapsedSeconds < warmupSeconds)
            return;
        if (startIteration < 0) {
            startIteration = p.iteration;
            startSeconds = p.elapsedSeconds;
            return;
        }
        lastIteration = p.iteration;
        lastSeconds = p.elapsedSeconds;
        if (lastIteration - startIteration >= minSteps && lastSeconds - startSeconds >= seconds) {
            done = true;
            control.requestStop();
        }
    };
    callbacks.onNote = [](const std::string &text) { std::fprintf(stderr, "note: %s\n", text.c_str()); };
    const Status s = runTraining(request, control, callbacks);
    if (!s.ok() && s.code != StatusCode::Cancelled)
        r.error = s.message;
    else if (lastIteration <= startIteration)
        r.error = "too few steps were reported to time";
    if (r.error.empty()) {
        r.steps = int(lastIteration - startIteration);
        r.stepSeconds = (lastSeconds - startSeconds) / r.steps;
        r.samplesPerSecond = batch / r.stepSeconds;
        r.gflops = r.gflopPerStep / r.stepSeconds;
    }
    return r;
}

// ------------------------------------------------------------- generation

struct GenResult {
    std::string label;
    double width = 1;
    Precision precision = Precision::Float32;
    int frameWidth = 0, frameHeight = 0;
    int repeats = 0;
    double secondsBest = 0, secondsMean = 0;
    double usefulGflop = 0;   // the padded frame once
    double computedGflop = 0; // every tile, overlaps included
    long peakKiB = -1, baselineKiB = -1;
    bool bufferCache = true; // large CPU buffers reused (net/CpuMemory.h)
    std::string error;
};

std::string selfExecutable()
{
    char buf[4096];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0)
        return {};
    buf[n] = 0;
    return buf;
}

// Runs this program again with `args` and returns its standard output.
bool runSelf(const std::vector<std::string> &args, std::string *out, std::string *error)
{
    const std::string exe = selfExecutable();
    if (exe.empty()) {
        *error = "cannot find this program (/proc/self/exe)";
        return false;
    }
    std::vector<std::string> all{exe};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (std::string &a : all)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) {
        *error = std::string("pipe: ") + std::strerror(errno);
        return false;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid < 0) {
        *error = std::string("fork: ") + std::strerror(errno);
        close(fds[0]);
        close(fds[1]);
        return false;
    }
    if (pid == 0) {
        dup2(fds[1], STDOUT_FILENO);
        close(fds[0]);
        close(fds[1]);
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(fds[1]);
    char buf[4096];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR)) {
        if (n > 0)
            out->append(buf, size_t(n));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        *error = WIFSIGNALED(status) ? "child killed by signal " + std::to_string(WTERMSIG(status))
                                     : "child exited with status " + std::to_string(WEXITSTATUS(status));
        return false;
    }
    return true;
}

// The child side: builds the network, renders two frames, interpolates them
// (warm-up, then `repeats` timed frames) and reports on one line.
int childGenerate(const Options &o)
{
    auto arg = [&](const char *k, const std::string &def) {
        auto it = o.childArgs.find(k);
        return it == o.childArgs.end() ? def : it->second;
    };
    const double width = std::atof(arg("width", "1").c_str());
    const Precision precision = arg("precision", "fp32") == "bf16" ? Precision::BFloat16 : Precision::Float32;
    const int fw = std::atoi(arg("w", "1754").c_str()), fh = std::atoi(arg("h", "1240").c_str());
    const int repeats = std::max(1, std::atoi(arg("repeats", "1").c_str()));
    const bool fullWarmup = arg("warmup", "frame") == "frame";
    // cache=0: without the cache of large CPU buffers (net/CpuMemory.h), to
    // show what it saves. Read when configureThreads installs it.
    if (arg("cache", "1") == "0")
        setenv("IB_CPU_MEMORY_CACHE", "0", 1);
    configureThreads(o.threads);
    auto dev = resolveDevice(o.device);
    if (!dev.ok()) {
        std::fprintf(stderr, "%s\n", dev.status().message.c_str());
        return 2;
    }
    const torch::Device device = *dev;
    torch::manual_seed(1);
    NetworkConfig config;
    config.shape.width = width;
    InbetweenNet net(config);
    net->to(device);
    const SyntheticScene scene = randomScene(11);
    const cv::Mat a = renderFrame(scene, 0.0, cv::Size(fw, fh));
    const cv::Mat b = renderFrame(scene, 1.0, cv::Size(fw, fh));
    NetworkInterpolator interpolator(net, device, precision);
    {
        // Warm-up: a whole frame, or (quick) one small tile to start the
        // thread pool and the allocator.
        if (fullWarmup) {
            interpolator.interpolate(a, b);
        } else {
            const cv::Rect r(0, 0, std::min(256, fw), std::min(256, fh));
            interpolator.interpolate(a(r).clone(), b(r).clone());
        }
    }
    sync(device);
    const long baseline = procStatusKiB("VmRSS");
    double best = 1e30, sum = 0;
    double check = 0;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        const cv::Mat out = interpolator.interpolate(a, b);
        sync(device);
        const double t = secondsSince(t0);
        best = std::min(best, t);
        sum += t;
        check += cv::mean(out)[0];
    }
    std::printf("IBRESULT best=%.6f mean=%.6f repeats=%d vmhwm=%ld baseline=%ld check=%.6f cache=%d\n", best, sum / repeats, repeats,
                procStatusKiB("VmHWM"), baseline, check / repeats, cpuMemoryCacheActive() ? 1 : 0);
    return std::isfinite(check) ? 0 : 4;
}

GenResult measureGeneration(const Options &o, const std::string &label, double width, Precision precision, cv::Size frame,
                            int repeats, bool fullWarmup, bool bufferCache)
{
    GenResult r;
    r.label = label;
    r.width = width;
    r.precision = precision;
    r.frameWidth = frame.width;
    r.frameHeight = frame.height;
    NetworkShape shape;
    shape.width = width;
    r.usefulGflop = forwardFlopsPerPixel(shape) * paddedPixels(frame.width, frame.height) / 1e9;
    r.computedGflop = forwardFlopsPerPixel(shape) * tiledPixels(frame.width, frame.height, TilingSettings{}) / 1e9;
    char widthText[32];
    std::snprintf(widthText, sizeof widthText, "%g", width);
    std::vector<std::string> args{"--child-generate",
                                  "--threads", std::to_string(o.threads),
                                  "--device", o.device,
                                  std::string("width=") + widthText,
                                  std::string("precision=") + precisionName(precision),
                                  "w=" + std::to_string(frame.width),
                                  "h=" + std::to_string(frame.height),
                                  "repeats=" + std::to_string(repeats),
                                  std::string("warmup=") + (fullWarmup ? "frame" : "tile"),
                                  std::string("cache=") + (bufferCache ? "1" : "0")};
    std::string out, error;
    if (!runSelf(args, &out, &error)) {
        r.error = error;
        return r;
    }
    const size_t at = out.find("IBRESULT ");
    if (at == std::string::npos) {
        r.error = "no result from the child process";
        return r;
    }
    double best = 0, mean = 0, check = 0;
    int reps = 0, cacheUsed = -1;
    long hwm = -1, base = -1;
    if (std::sscanf(out.c_str() + at, "IBRESULT best=%lf mean=%lf repeats=%d vmhwm=%ld baseline=%ld check=%lf cache=%d", &best,
                    &mean, &reps, &hwm, &base, &check, &cacheUsed) != 7) {
        r.error = "unreadable result from the child process: " + out.substr(at);
        return r;
    }
    // Under AddressSanitizer (or IB_CPU_MEMORY_CACHE=0 around the bench)
    // the cache is never installed; say so rather than mislabel the line.
    r.bufferCache = cacheUsed == 1;
    r.secondsBest = best;
    r.secondsMean = mean;
    r.repeats = reps;
    r.peakKiB = hwm;
    r.baselineKiB = base;
    return r;
}

// ------------------------------------------------------- motion alone

// Seconds for the three ×4 inbetweens of one pair from motion alone, best
// of `repeats` each: made each from the pair (what MotionInterpolator does)
// and in SPEC.md §5's order (1/4 and 3/4 from the generated 1/2, the base
// class's inbetweens()), with the threads configured; and from the pair
// again on one thread (OpenCV's and runSideBySide's), where the two
// directions' flows cannot run side by side; and along arcs through the
// drawings around the pair (MotionSettings::arcs): alone, all four flows
// measured (a pair sharing no drawing with it went just before), and in
// order, right after the pair before it, whose flows from its second
// drawing are two of the four; for line art the same with each flow
// three fused (MotionFlow::Fused, calibration's default for line art).
// They alternate, so that drift in the machine's speed reaches all alike.
// `drawings`: eight consecutive; the pair is drawings 1 and 2.
struct MotionPairTimes {
    double fromPair = 0;
    double specOrder = 0;
    double fromPairOneThread = 0;
    double alongArcs = 0, alongArcsInOrder = 0;
    double fusedAlongArcs = 0, fusedAlongArcsInOrder = 0; // line art only; 0 for cels
};
MotionPairTimes measureMotionPair(DrawingMode mode, const std::vector<cv::Mat> &drawings, int repeats)
{
    const cv::Mat &a = drawings.at(1), &b = drawings.at(2);
    MotionInterpolator motion(mode, MotionSettings{});
    MotionSettings withArcs;
    withArcs.arcs = true;
    MotionSettings fused = withArcs;
    fused.flow = MotionFlow::Fused;
    MotionInterpolator motionAlongArcs(mode, withArcs), fusedAlongArcs(mode, fused);
    MotionPairTimes best;
    auto timed = [](auto &&run) {
        const auto t0 = Clock::now();
        const std::vector<cv::Mat> out = run();
        return out.size() == 3 ? secondsSince(t0) : 0.0;
    };
    auto keepBest = [](double &kept, double seconds, int r) { kept = r == 0 ? seconds : std::min(kept, seconds); };
    // 5 → 6 (with 4 and 7 around) shares no drawing with 1 → 2 (0 to 3),
    // so neither its flows nor its drawings' flow inputs; 2 → 3 follows 1 → 2.
    auto alongArcs = [&](MotionInterpolator &m, int first) {
        return timed([&] { return m.inbetweens(drawings.at(size_t(first)), drawings.at(size_t(first + 1)), 4,
                                               DrawingsAround{drawings.at(size_t(first - 1)), drawings.at(size_t(first + 2))}); });
    };
    for (int r = 0; r < repeats; ++r) {
        keepBest(best.fromPair, timed([&] { return motion.inbetweens(a, b, 4); }), r);
        keepBest(best.specOrder, timed([&] { return motion.Interpolator::inbetweens(a, b, 4); }), r);
        const int threads = cv::getNumThreads(), sideBySide = sideBySideThreads();
        cv::setNumThreads(1);
        setSideBySideThreads(1);
        keepBest(best.fromPairOneThread, timed([&] { return motion.inbetweens(a, b, 4); }), r);
        cv::setNumThreads(threads);
        setSideBySideThreads(sideBySide);
        for (bool fusedFlows : {false, true}) {
            if (fusedFlows && mode != DrawingMode::Scan)
                break; // cels are never fused
            MotionInterpolator &m = fusedFlows ? fusedAlongArcs : motionAlongArcs;
            alongArcs(m, 5);
            keepBest(fusedFlows ? best.fusedAlongArcs : best.alongArcs, alongArcs(m, 1), r);
            keepBest(fusedFlows ? best.fusedAlongArcsInOrder : best.alongArcsInOrder, alongArcs(m, 2), r);
        }
    }
    return best;
}

// ------------------------------------------------------- data preparation

struct DataResult {
    std::string preset;
    int batch = 0, cropWidth = 0, cropHeight = 0, batches = 0;
    double secondsPerBatch = 0;
    double stepSeconds = 0; // fp32 training step, idle machine
    double percent = 0;
};

// What BatchPrefetcher::produce does per batch (sampler.next() × batch,
// then toBatch), timed on this thread with OpenCV on one thread as there.
double measureDataPreparation(const std::string &preset, int batch, cv::Size crop,
                              const std::shared_ptr<const std::vector<cv::Mat>> &drawings, int batches)
{
    const TrainingSettings settings = *presetSettings(preset);
    AugmentationSettings aug;
    aug.translationRange = settings.translationRange;
    aug.rotationDegrees = settings.rotationDegrees;
    aug.rotationProbability = settings.rotationProbability;
    const cv::Size image = drawings->front().size();
    aug.crop = cv::Size(std::min(roundUp16(crop.width), roundUp16(image.width)),
                        std::min(roundUp16(crop.height), roundUp16(image.height)));
    TripletSampler sampler(drawings, paperTriplets(int(drawings->size())), aug, settings.seed);
    const int previousThreads = cv::getNumThreads();
    cv::setNumThreads(1);
    auto oneBatch = [&] {
        std::vector<cv::Mat> first, target, second;
        for (int i = 0; i < batch; ++i) {
            TrainingSample s = sampler.next();
            first.push_back(std::move(s.first));
            target.push_back(std::move(s.target));
            second.push_back(std::move(s.second));
        }
        const torch::Tensor a = toBatch(first), t = toBatch(target), b = toBatch(second);
        return a.size(0) + t.size(0) + b.size(0);
    };
    oneBatch(); // warm-up
    const auto t0 = Clock::now();
    int64_t n = 0;
    for (int i = 0; i < batches; ++i)
        n += oneBatch();
    const double perBatch = secondsSince(t0) / batches;
    cv::setNumThreads(previousThreads);
    return n == int64_t(3) * batch * batches ? perBatch : -1;
}

// ------------------------------------------------------------------ JSON

QJsonObject peakJson(const Peak &p)
{
    QJsonObject o;
    QJsonArray points;
    for (const PeakPoint &q : p.points) {
        QJsonObject j;
        j[qs("channels")] = q.channels;
        j[qs("batch")] = q.batch;
        j[qs("height")] = q.height;
        j[qs("width")] = q.width;
        j[qs("fp32_gflops")] = q.fp32;
        j[qs("fp32_nhwc_gflops")] = q.fp32Nhwc;
        j[qs("bf16_autocast_gflops")] = q.bf16Autocast;
        j[qs("bf16_autocast_nhwc_gflops")] = q.bf16AutocastNhwc;
        j[qs("bf16_native_gflops")] = q.bf16Native;
        points.append(j);
    }
    o[qs("points")] = points;
    o[qs("fp32_gflops")] = p.fp32;
    o[qs("fp32_channels")] = p.fp32Channels;
    o[qs("fp32_path")] = qs(p.fp32Path);
    o[qs("bf16_gflops")] = p.bf16;
    o[qs("bf16_channels")] = p.bf16Channels;
    o[qs("bf16_path")] = qs(p.bf16Path);
    return o;
}

QJsonObject trainJson(const TrainResult &r, const Peak &peak)
{
    QJsonObject o;
    o[qs("preset")] = qs(r.preset);
    o[qs("precision")] = qs(precisionName(r.precision));
    o[qs("busy")] = r.busy;
    o[qs("batch")] = r.batch;
    o[qs("crop_width")] = r.cropWidth;
    o[qs("crop_height")] = r.cropHeight;
    o[qs("gflop_per_step")] = r.gflopPerStep;
    if (!r.error.empty()) {
        o[qs("error")] = qs(r.error);
        return o;
    }
    o[qs("timed_steps")] = r.steps;
    o[qs("step_seconds")] = r.stepSeconds;
    o[qs("samples_per_second")] = r.samplesPerSecond;
    o[qs("gflops")] = r.gflops;
    if (peakFor(peak, r.precision) > 0)
        o[qs("ratio_to_peak")] = r.gflops / peakFor(peak, r.precision);
    return o;
}

QJsonObject genJson(const GenResult &r, const Peak &peak)
{
    QJsonObject o;
    o[qs("label")] = qs(r.label);
    o[qs("network_width")] = r.width;
    o[qs("precision")] = qs(precisionName(r.precision));
    o[qs("frame_width")] = r.frameWidth;
    o[qs("frame_height")] = r.frameHeight;
    o[qs("useful_gflop")] = r.usefulGflop;
    o[qs("computed_gflop")] = r.computedGflop;
    if (!r.error.empty()) {
        o[qs("error")] = qs(r.error);
        return o;
    }
    o[qs("repeats")] = r.repeats;
    o[qs("seconds_best")] = r.secondsBest;
    o[qs("seconds_mean")] = r.secondsMean;
    o[qs("computed_gflops")] = r.computedGflop / r.secondsBest;
    o[qs("useful_gflops")] = r.usefulGflop / r.secondsBest;
    if (peakFor(peak, r.precision) > 0)
        o[qs("ratio_to_peak")] = r.computedGflop / r.secondsBest / peakFor(peak, r.precision);
    o[qs("peak_rss_mib")] = r.peakKiB / 1024.0;
    o[qs("rss_before_mib")] = r.baselineKiB / 1024.0;
    o[qs("buffer_cache")] = r.bufferCache;
    return o;
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    std::string error;
    if (!parseOptions(argc, argv, &o, &error)) {
        std::fprintf(stderr, "bench-inbetween: %s\n", error.c_str());
        printUsage(stderr);
        return 2;
    }
    if (o.child)
        return childGenerate(o);

    auto want = [&](const char *section) { return o.only.empty() || o.only.count(section) > 0; };
    const int repeats = o.repeats > 0 ? o.repeats : (o.quick ? 2 : 3);
    const double peakSeconds = o.seconds > 0 ? o.seconds : (o.quick ? 0.1 : 1.0);
    configureThreads(o.threads);
    auto resolved = resolveDevice(o.device);
    if (!resolved.ok()) {
        std::fprintf(stderr, "bench-inbetween: %s\n", resolved.status().message.c_str());
        return 2;
    }
    const torch::Device device = *resolved;
    const auto wallStart = Clock::now();
    // Figures that failed or came out zero or not finite: the exit status says so.
    std::vector<std::string> problems;
    auto checkFigure = [&](const std::string &what, double v) {
        if (!(std::isfinite(v) && v > 0))
            problems.push_back(what + " = " + std::to_string(v));
    };

    // ---- the machine
    QJsonObject root, machine;
    std::printf("bench-inbetween%s\n", o.quick ? "  (--quick: short measurements at reduced sizes; a smoke check, not figures to report)" : "");
    std::printf("CPU: %s; %u logical CPUs, %d physical cores; flags:", cpuModel().c_str(), std::thread::hardware_concurrency(),
                physicalCoreCount());
    QJsonArray flags;
    for (const std::string &f : cpuFlagsOfInterest()) {
        std::printf(" %s", f.c_str());
        flags.append(qs(f));
    }
    std::printf("\nLibTorch %s; intra-op threads %d (%s), inter-op threads %d; device %s\n", TORCH_VERSION,
                torch::get_num_threads(), o.threads > 0 ? "--threads" : "physical cores", torch::get_num_interop_threads(),
                device.str().c_str());
    QJsonArray config;
    for (const std::string &line : torchConfigLines()) {
        std::printf("  %s\n", line.c_str());
        config.append(qs(line));
    }
    QJsonArray libs;
    std::printf("  mapped compute libraries:");
    for (const std::string &lib : mappedComputeLibraries()) {
        std::printf(" %s", lib.c_str());
        libs.append(qs(lib));
    }
    std::printf("\n");
    machine[qs("mapped_libraries")] = libs;
    machine[qs("cpu")] = qs(cpuModel());
    machine[qs("logical_cpus")] = int(std::thread::hardware_concurrency());
    machine[qs("physical_cores")] = physicalCoreCount();
    machine[qs("cpu_flags")] = flags;
    machine[qs("torch_version")] = qs(TORCH_VERSION);
    machine[qs("intra_op_threads")] = torch::get_num_threads();
    machine[qs("device")] = qs(device.str());
    machine[qs("torch_config")] = config;
    machine[qs("parallel_info")] = qs(at::get_parallel_info());
    root[qs("machine")] = machine;
    root[qs("quick")] = o.quick;
    root[qs("flop_convention")] = qs("1 multiply-add = 2 FLOP; 3x3 convolutions only; training step = 3 x forward");

    // ---- 4. FLOP counts (printed first: everything else uses them)
    if (want("flops")) {
        std::printf("\n== 4. FLOP counts from the layer table (1 multiply-add = 2 FLOP; convolutions only) ==\n");
        QJsonArray shapes;
        for (double width : {1.0, presetSettings("quick")->network.shape.width}) {
            NetworkShape shape;
            shape.width = width;
            const auto layers = layerCosts(shape);
            const std::string mismatch = checkAgainstNetwork(shape, layers);
            NetworkConfig cfg;
            cfg.shape = shape;
            InbetweenNet net(cfg);
            const double macs = multiplyAddsPerPixel(shape);
            std::printf("   %s: %zu convolutions, %lld parameters, %.0f multiply-adds per pixel = %.0f FLOP/pixel forward%s\n",
                        shapeLabel(width).c_str(), layers.size(), (long long)parameterCount(*net), macs, 2 * macs,
                        mismatch.empty() ? "; matches the network's modules" : "");
            if (!mismatch.empty()) {
                std::printf("   MISMATCH: %s\n", mismatch.c_str());
                problems.push_back("layer table vs network (" + shapeLabel(width) + "): " + mismatch);
            }
            const double f = 2 * macs;
            std::printf("     forward 256x256: %.2f GFLOP, 1024x512: %.2f GFLOP, 1754x1240 (padded 1760x1248): %.1f GFLOP"
                        " (tiled: %.1f GFLOP computed)\n",
                        f * 256 * 256 / 1e9, f * 1024 * 512 / 1e9, f * paddedPixels(1754, 1240) / 1e9,
                        f * tiledPixels(1754, 1240, TilingSettings{}) / 1e9);
            QJsonObject s;
            s[qs("width")] = width;
            s[qs("convolutions")] = int(layers.size());
            s[qs("parameters")] = double(parameterCount(*net));
            s[qs("multiply_adds_per_pixel")] = macs;
            s[qs("forward_flop_per_pixel")] = f;
            s[qs("matches_network")] = mismatch.empty();
            QJsonArray rows;
            for (const LayerCost &c : layers) {
                QJsonObject r;
                r[qs("layer")] = c.layer;
                r[qs("stream")] = qs(c.stream);
                r[qs("in")] = c.in;
                r[qs("out")] = c.out;
                r[qs("stride")] = c.stride;
                r[qs("output_divisor")] = c.outDivisor;
                r[qs("multiply_adds_per_pixel")] = c.macsPerPixel;
                rows.append(r);
            }
            s[qs("layers")] = rows;
            shapes.append(s);
            if (width == 1.0) {
                std::printf("     %5s %6s %5s %5s %6s %8s %12s %6s\n", "layer", "stream", "in", "out", "stride", "out size",
                            "MAC/pixel", "share");
                for (const LayerCost &c : layers)
                    std::printf("     %5d %6s %5d %5d %6d %8s %12.1f %5.1f%%\n", c.layer, c.stream, c.in, c.out, c.stride,
                                ("1/" + std::to_string(c.outDivisor)).c_str(), c.macsPerPixel, 100 * c.macsPerPixel / macs);
            }
        }
        root[qs("flops")] = shapes;
    }

    // ---- 1. peak
    Peak peak;
    if (want("peak") || want("train") || want("generate")) {
        if (!want("peak"))
            std::printf("\n(the peak is measured too: training and generation figures are ratios to it)\n");
        peak = measurePeak(o, device, peakSeconds, repeats);
        for (const PeakPoint &p : peak.points) {
            const std::string c = std::to_string(p.channels) + " channels";
            checkFigure("peak fp32 " + c, p.fp32);
            checkFigure("peak fp32 NHWC " + c, p.fp32Nhwc);
            checkFigure("peak bf16 autocast " + c, p.bf16Autocast);
            checkFigure("peak bf16 autocast NHWC " + c, p.bf16AutocastNhwc);
            checkFigure("peak bf16 native " + c, p.bf16Native);
        }
        root[qs("peak")] = peakJson(peak);
    }

    // Drawings for training and data preparation.
    std::shared_ptr<const std::vector<cv::Mat>> drawings;
    std::string drawingsLabel;
    if (want("train") || want("data")) {
        if (!o.cut.empty()) {
            auto cut = loadCut(o.cut);
            if (!cut.ok()) {
                std::fprintf(stderr, "bench-inbetween: %s\n", cut.status().message.c_str());
                return 3;
            }
            drawingsLabel = o.cut + " (" + std::to_string(cut->count()) + " drawings)";
            drawings = std::make_shared<const std::vector<cv::Mat>>(std::move(cut->drawings));
        } else {
            SceneOptions scene;
            drawings = std::make_shared<const std::vector<cv::Mat>>(renderFrames(randomScene(7, scene), 9, cv::Size(1280, 800)));
            drawingsLabel = "synthetic cut, 9 drawings of 1280x800";
        }
        if (drawings->size() < 3) {
            std::fprintf(stderr, "bench-inbetween: training needs at least 3 drawings\n");
            return 3;
        }
    }

    // ---- 2. training (and 5. busy)
    struct TrainConfig {
        std::string preset;
        int batch;
        cv::Size crop;
        int warmup, minSteps;
        double seconds;
    };
    std::vector<TrainConfig> trainConfigs;
    {
        const TrainingSettings q = *presetSettings("quick");
        const TrainingSettings s = *presetSettings("scan");
        // --quick: the scan preset on half-size crops (512x256) and few steps.
        trainConfigs.push_back({"quick", q.batchSize, cv::Size(q.cropWidth, q.cropHeight), o.quick ? 1 : 2, o.quick ? 2 : 5,
                                o.quick ? 1.0 : 10.0});
        trainConfigs.push_back({"scan", o.scanBatch,
                                o.quick ? cv::Size(s.cropWidth / 2, s.cropHeight / 2) : cv::Size(s.cropWidth, s.cropHeight),
                                1, o.quick ? 1 : 3, o.quick ? 0.0 : 10.0});
    }
    std::map<std::string, TrainResult> idleFp32; // by preset, for the data section
    QJsonArray trainingJson;
    auto printTrain = [&](const TrainResult &r, const TrainResult *idle) {
        const std::string what = std::string(r.busy ? "busy " : "") + (r.adaptiveThreads ? "adaptive " : "") + "training " + r.preset + " " + precisionName(r.precision);
        if (!r.error.empty())
            problems.push_back(what + ": " + r.error);
        else
            checkFigure(what + " samples/s", r.samplesPerSecond);
        if (!r.error.empty()) {
            std::printf("   %-6s %-5s %5d %9s  failed: %s\n", r.preset.c_str(), precisionName(r.precision), r.batch,
                        (std::to_string(r.cropWidth) + "x" + std::to_string(r.cropHeight)).c_str(), r.error.c_str());
            return;
        }
        const double pk = peakFor(peak, r.precision);
        std::printf("   %-6s %-5s %5d %9s %8.1f %9.3f %10.2f %9.1f %7.1f%%", r.preset.c_str(), precisionName(r.precision),
                    r.batch, (std::to_string(r.cropWidth) + "x" + std::to_string(r.cropHeight)).c_str(), r.gflopPerStep,
                    r.stepSeconds, r.samplesPerSecond, r.gflops, pk > 0 ? 100 * r.gflops / pk : 0.0);
        if (idle && idle->error.empty() && idle->samplesPerSecond > 0)
            std::printf("  %5.1f%% of idle", 100 * r.samplesPerSecond / idle->samplesPerSecond);
        std::printf("  (%d steps)\n", r.steps);
        std::fflush(stdout);
    };
    const char *trainHeader = "   %-6s %-5s %5s %9s %8s %9s %10s %9s %8s\n";
    if (want("train")) {
        std::printf("\n== 2. Training (runTraining: prefetcher, autocast, loss, Adam; %s) ==\n", drawingsLabel.c_str());
        std::printf("   GFLOP/step = 3 x forward; ratio to the peak of the same precision\n");
        std::printf(trainHeader, "preset", "prec", "batch", "crop", "GFLOP", "s/step", "samples/s", "GFLOP/s", "of peak");
        std::map<std::string, TrainResult> idle;
        for (const TrainConfig &c : trainConfigs) {
            for (Precision p : {Precision::Float32, Precision::BFloat16}) {
                TrainResult r = measureTraining(c.preset, p, c.batch, c.crop, drawings, device, c.warmup, c.minSteps, c.seconds, false);
                printTrain(r, nullptr);
                trainingJson.append(trainJson(r, peak));
                idle[c.preset + precisionName(p)] = r;
                if (p == Precision::Float32)
                    idleFp32[c.preset] = r;
            }
        }
        {
            QJsonObject speedups;
            std::printf("   bf16 speed-up over fp32 (samples/s):");
            for (const TrainConfig &c : trainConfigs) {
                const TrainResult &f = idle[c.preset + "fp32"], &b = idle[c.preset + "bf16"];
                if (f.error.empty() && b.error.empty() && f.samplesPerSecond > 0) {
                    std::printf("  %s %.2fx", c.preset.c_str(), b.samplesPerSecond / f.samplesPerSecond);
                    speedups[qs(c.preset)] = b.samplesPerSecond / f.samplesPerSecond;
                }
            }
            std::printf("\n");
            root[qs("training_bf16_speedup")] = speedups;
        }
        // ---- 5. busy machine
        if (o.busy) {
            std::printf("\n== 5. Busy machine: the same training while a child process spins on one core ==\n");
            std::printf(trainHeader, "preset", "prec", "batch", "crop", "GFLOP", "s/step", "samples/s", "GFLOP/s", "of peak");
            Spinner spinner;
            if (!spinner.ok()) {
                std::printf("   could not start the spinning process\n");
            } else {
                QJsonArray busyJson;
                // Fixed: the configured threads throughout. Adaptive: as the
                // app trains (TrainingRequest::adaptiveThreads), timed once
                // the thread tuner has had time to settle.
                for (bool adaptive : {false, true}) {
                    std::printf("   %s\n", adaptive ? "adaptive threads (the app's default; timed after the tuner settles):"
                                                    : "fixed threads (as configured):");
                    for (const TrainConfig &c : trainConfigs) {
                        for (Precision p : {Precision::Float32, Precision::BFloat16}) {
                            const double settle = adaptive ? (o.quick ? 5.0 : c.preset == "quick" ? 20.0 : 60.0) : 0.0;
                            TrainResult r = measureTraining(c.preset, p, c.batch, c.crop, drawings, device, c.warmup, c.minSteps,
                                                            c.seconds, true, adaptive, settle);
                            const TrainResult &base = idle[c.preset + precisionName(p)];
                            printTrain(r, &base);
                            QJsonObject j = trainJson(r, peak);
                            j[qs("adaptive_threads")] = adaptive;
                            if (r.error.empty() && base.error.empty() && base.samplesPerSecond > 0)
                                j[qs("ratio_to_idle")] = r.samplesPerSecond / base.samplesPerSecond;
                            busyJson.append(j);
                        }
                    }
                }
                root[qs("training_busy")] = busyJson;
            }
        }
        root[qs("training")] = trainingJson;
    }

    // ---- 3. generation
    if (want("generate")) {
        const double quickWidth = presetSettings("quick")->network.shape.width;
        // --quick: frames at half size per side, one timed frame, warm-up on one tile.
        const cv::Size frame = o.quick ? cv::Size(877, 620) : cv::Size(1754, 1240);
        const cv::Size a4 = o.quick ? cv::Size(1754, 1240) : cv::Size(3508, 2480);
        const int genRepeats = o.repeats > 0 ? o.repeats : (o.quick ? 1 : 3);
        std::printf("\n== 3. Generation (NetworkInterpolator, tiles %d+%d; each line in its own child process) ==\n",
                    TilingSettings{}.tileSize, TilingSettings{}.margin);
        std::printf("   GFLOP/s = every tile's convolutions (overlaps included) / best time; useful = the padded frame once\n");
        std::printf("   %-22s %-5s %10s %8s %9s %8s %8s %9s %10s\n", "network", "prec", "frame", "s/frame", "GFLOP/s", "useful",
                    "of peak", "peak RSS", "RSS before");
        struct GenConfig {
            std::string label;
            double width;
            Precision precision;
            cv::Size frame;
            int repeats;
            bool fullWarmup;
            bool bufferCache = true;
        };
        std::vector<GenConfig> configs;
        for (Precision p : {Precision::Float32, Precision::BFloat16})
            configs.push_back({"width 1", 1.0, p, frame, genRepeats, !o.quick});
        for (Precision p : {Precision::Float32, Precision::BFloat16})
            configs.push_back({"quick (" + shapeLabel(quickWidth) + ")", quickWidth, p, frame, genRepeats, !o.quick});
        // The A4-at-600-dpi frame: its peak memory above all, one timed frame.
        configs.push_back({"width 1", 1.0, Precision::Float32, a4, 1, false});
        // What the cache of large CPU buffers saves: the first line again
        // with LibTorch's own allocator (every large tensor a fresh mmap).
        configs.push_back({"width 1, no buffer cache", 1.0, Precision::Float32, frame, genRepeats, !o.quick, false});
        QJsonArray genJsonArray;
        std::vector<GenResult> results;
        for (const GenConfig &c : configs) {
            const GenResult r = measureGeneration(o, c.label, c.width, c.precision, c.frame, c.repeats, c.fullWarmup, c.bufferCache);
            results.push_back(r);
            const std::string size = std::to_string(c.frame.width) + "x" + std::to_string(c.frame.height);
            const std::string what = "generation " + c.label + " " + precisionName(c.precision) + " " +
                                     std::to_string(c.frame.width) + "x" + std::to_string(c.frame.height);
            if (!r.error.empty())
                problems.push_back(what + ": " + r.error);
            else {
                checkFigure(what + " seconds", r.secondsBest);
                checkFigure(what + " peak RSS", double(r.peakKiB));
            }
            if (!r.error.empty()) {
                std::printf("   %-22s %-5s %10s  failed: %s\n", c.label.c_str(), precisionName(c.precision), size.c_str(),
                            r.error.c_str());
            } else {
                const double gf = r.computedGflop / r.secondsBest;
                const double pk = peakFor(peak, c.precision);
                std::printf("   %-22s %-5s %10s %8.2f %9.1f %8.1f %7.1f%% %6.0f MiB %6.0f MiB\n", c.label.c_str(),
                            precisionName(c.precision), size.c_str(), r.secondsBest, gf, r.usefulGflop / r.secondsBest,
                            pk > 0 ? 100 * gf / pk : 0.0, r.peakKiB / 1024.0, r.baselineKiB / 1024.0);
                if (r.bufferCache != c.bufferCache)
                    std::printf("   (the line above ran %s the cache of large CPU buffers)\n", r.bufferCache ? "with" : "without");
            }
            std::fflush(stdout);
            genJsonArray.append(genJson(r, peak));
        }
        root[qs("generation")] = genJsonArray;
        // bf16 against fp32 for each network at the same frame size.
        QJsonObject speedups;
        std::printf("   bf16 speed-up over fp32 (s/frame):");
        for (size_t i = 0; i + 1 < results.size(); ++i) {
            const GenResult &f = results[i], &b = results[i + 1];
            if (f.precision != Precision::Float32 || b.precision != Precision::BFloat16 || f.width != b.width ||
                f.frameWidth != b.frameWidth || !f.error.empty() || !b.error.empty() || b.secondsBest <= 0)
                continue;
            std::printf("  %s %.2fx", f.label.c_str(), f.secondsBest / b.secondsBest);
            speedups[qs(f.label)] = f.secondsBest / b.secondsBest;
        }
        std::printf("\n");
        root[qs("generation_bf16_speedup")] = speedups;
    }

    // ---- 7. motion alone (before 6: it needs no training figures)
    if (want("motion")) {
        const cv::Size frame = o.quick ? cv::Size(877, 620) : cv::Size(1754, 1240);
        const int repeats = o.repeats > 0 ? o.repeats : (o.quick ? 1 : 5);
        // Eight consecutive drawings: the pair is the second and third.
        const std::vector<cv::Mat> drawings = renderFrames(randomScene(7), 8, frame);
        std::printf("\n== 7. Motion alone at x4 (MotionInterpolator, one pair of %dx%d synthetic drawings, best of %d, %d threads) ==\n",
                    frame.width, frame.height, repeats, cv::getNumThreads());
        std::printf("   %-5s %15s %15s %9s %16s %12s %12s %12s %12s\n", "mode", "from the pair s", "SPEC 5 order s", "speed-up",
                    "pair, 1 thread s", "arcs s", "in order s", "fused s", "in order s");
        QJsonArray motionJson;
        for (DrawingMode mode : {DrawingMode::Scan, DrawingMode::Cel}) {
            const char *name = mode == DrawingMode::Scan ? "scan" : "cel";
            const MotionPairTimes times = measureMotionPair(mode, drawings, repeats);
            const double direct = times.fromPair, bisected = times.specOrder;
            checkFigure(std::string("motion alone ") + name + " from the pair seconds", direct);
            checkFigure(std::string("motion alone ") + name + " SPEC order seconds", bisected);
            checkFigure(std::string("motion alone ") + name + " from the pair, one thread seconds", times.fromPairOneThread);
            checkFigure(std::string("motion alone ") + name + " along arcs seconds", times.alongArcs);
            checkFigure(std::string("motion alone ") + name + " along arcs in order seconds", times.alongArcsInOrder);
            char fusedColumns[2][32] = {"-", "-"}; // cels are never fused
            if (mode == DrawingMode::Scan) {
                checkFigure(std::string("motion alone ") + name + " fused along arcs seconds", times.fusedAlongArcs);
                checkFigure(std::string("motion alone ") + name + " fused along arcs in order seconds", times.fusedAlongArcsInOrder);
                std::snprintf(fusedColumns[0], sizeof fusedColumns[0], "%.3f", times.fusedAlongArcs);
                std::snprintf(fusedColumns[1], sizeof fusedColumns[1], "%.3f", times.fusedAlongArcsInOrder);
            }
            std::printf("   %-5s %15.3f %15.3f %8.2fx %16.3f %12.3f %12.3f %12s %12s\n", name, direct, bisected,
                        direct > 0 ? bisected / direct : 0.0, times.fromPairOneThread, times.alongArcs, times.alongArcsInOrder,
                        fusedColumns[0], fusedColumns[1]);
            QJsonObject j;
            j[qs("mode")] = qs(name);
            j[qs("width")] = frame.width;
            j[qs("height")] = frame.height;
            j[qs("seconds_from_pair")] = direct;
            j[qs("seconds_spec_order")] = bisected;
            j[qs("seconds_from_pair_one_thread")] = times.fromPairOneThread;
            j[qs("seconds_along_arcs")] = times.alongArcs;
            j[qs("seconds_along_arcs_in_order")] = times.alongArcsInOrder;
            if (mode == DrawingMode::Scan) {
                j[qs("seconds_fused_along_arcs")] = times.fusedAlongArcs;
                j[qs("seconds_fused_along_arcs_in_order")] = times.fusedAlongArcsInOrder;
            }
            j[qs("opencv_threads")] = cv::getNumThreads();
            motionJson.append(j);
        }
        std::fflush(stdout);
        root[qs("motion_alone")] = motionJson;
    }

    // ---- 6. data preparation
    if (want("data")) {
        std::printf("\n== 6. Data preparation per batch (sampler + augmentation + toBatch, one OpenCV thread) vs step ==\n");
        std::printf("   %-6s %5s %9s %12s %12s %8s\n", "preset", "batch", "crop", "prep s", "step s", "share");
        QJsonArray dataJson;
        for (const TrainConfig &c : trainConfigs) {
            DataResult d;
            d.preset = c.preset;
            d.batch = c.batch;
            d.batches = o.quick ? 2 : 10;
            const cv::Size image = drawings->front().size();
            d.cropWidth = std::min(roundUp16(c.crop.width), roundUp16(image.width));
            d.cropHeight = std::min(roundUp16(c.crop.height), roundUp16(image.height));
            d.secondsPerBatch = measureDataPreparation(c.preset, c.batch, c.crop, drawings, d.batches);
            auto it = idleFp32.find(c.preset);
            if (it == idleFp32.end()) {
                // The training section was not run: time the step here.
                const TrainResult r = measureTraining(c.preset, Precision::Float32, c.batch, c.crop, drawings, device, c.warmup,
                                                      c.minSteps, c.seconds, false);
                it = idleFp32.emplace(c.preset, r).first;
            }
            d.stepSeconds = it->second.error.empty() ? it->second.stepSeconds : 0;
            d.percent = d.stepSeconds > 0 ? 100 * d.secondsPerBatch / d.stepSeconds : 0;
            checkFigure("data preparation " + c.preset + " seconds per batch", d.secondsPerBatch);
            checkFigure("data preparation " + c.preset + " step seconds", d.stepSeconds);
            std::printf("   %-6s %5d %9s %12.4f %12.4f %7.1f%%\n", c.preset.c_str(), c.batch,
                        (std::to_string(d.cropWidth) + "x" + std::to_string(d.cropHeight)).c_str(), d.secondsPerBatch,
                        d.stepSeconds, d.percent);
            QJsonObject j;
            j[qs("preset")] = qs(d.preset);
            j[qs("batch")] = d.batch;
            j[qs("crop_width")] = d.cropWidth;
            j[qs("crop_height")] = d.cropHeight;
            j[qs("batches_timed")] = d.batches;
            j[qs("prep_seconds_per_batch")] = d.secondsPerBatch;
            j[qs("step_seconds_fp32")] = d.stepSeconds;
            j[qs("percent_of_step")] = d.percent;
            dataJson.append(j);
        }
        root[qs("data_preparation")] = dataJson;
    }

    const double wall = secondsSince(wallStart);
    std::printf("\ntotal %.1f s\n", wall);
    root[qs("total_seconds")] = wall;
    QJsonArray problemsJson;
    for (const std::string &p : problems)
        problemsJson.append(qs(p));
    root[qs("problems")] = problemsJson;
    if (!o.json.empty()) {
        QFile f(QString::fromStdString(o.json));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(QJsonDocument(root).toJson()) < 0) {
            std::fprintf(stderr, "bench-inbetween: cannot write %s\n", o.json.c_str());
            return 4;
        }
        std::printf("wrote %s\n", o.json.c_str());
    }
    if (!problems.empty()) {
        std::printf("\nPROBLEMS (%zu):\n", problems.size());
        for (const std::string &p : problems)
            std::printf("  %s\n", p.c_str());
        return 5;
    }
    return 0;
}
