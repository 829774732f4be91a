// libFuzzer target: the drawing decoder (decodeDrawing), on bytes as they
// would come from a file in a cut folder. Any input must give a drawing or
// a bad-input Status; a crash, a hang, a leak or an exception escaping is a
// bug. The first byte picks the name the bytes are given (the extension
// takes part in the checks), so the fuzzer explores mismatched names too.
#include "io/ImageIo.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const kNames[] = {"drawing.png", "drawing.tif", "drawing.jpg", "drawing.bmp", "drawing"};
    const char *name = kNames[size > 0 ? data[0] % 5 : 0];
    const std::vector<unsigned char> bytes(data + (size > 0 ? 1 : 0), data + size);
    std::string note;
    const auto drawing = ib::decodeDrawing(bytes, name, &note);
    if (drawing.ok()) {
        // What the rest of the engine relies on: RGB float in [0, 1].
        const cv::Mat &m = *drawing;
        if (m.type() != CV_32FC3 || m.empty())
            __builtin_trap();
        double lo = 0, hi = 0;
        cv::minMaxLoc(m.reshape(1), &lo, &hi);
        if (!(lo >= 0.0 && hi <= 1.0))
            __builtin_trap();
    } else if (drawing.status().message.empty()) {
        __builtin_trap(); // every refusal says why
    }
    return 0;
}
